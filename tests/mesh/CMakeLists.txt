likeness_add_test_suite(likeness_mesh_tests SHARED
  SOURCES
    mesh_writer_test.cpp
    obj_reader_test.cpp
    stl_reader_test.cpp
    ply_reader_test.cpp
    ply_colors_test.cpp
    off_reader_test.cpp
    gltf_writer_test.cpp
    mesh_reader_test.cpp
    skull_scale_test.cpp
    broken_files_test.cpp
    shared_data_test.cpp
    weld_vertices_test.cpp
    connected_components_test.cpp
    vertex_normals_test.cpp
    taubin_smooth_test.cpp
    vertex_adjacency_test.cpp
    decimate_test.cpp
    triangulate_polygon_test.cpp
    polygon_faces_test.cpp
    gltf_reader_test.cpp
    mesh_topology_test.cpp
  LIBS likeness::mesh
  LABELS mesh)

# Debian's assimp-testmodels corpus (100 mesh files from many exporters), read where the package is installed.
set(LIKENESS_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "The assimp-testmodels corpus, for likeness_mesh_corpus")
add_executable(likeness_mesh_corpus corpus_test.cpp)
target_link_libraries(likeness_mesh_corpus PRIVATE likeness_test_main likeness::mesh)
if(IS_DIRECTORY "${LIKENESS_ASSIMP_MODELS}")
  add_test(NAME likeness_mesh_corpus COMMAND likeness_mesh_corpus)
  set_tests_properties(likeness_mesh_corpus PROPERTIES LABELS "mesh;corpus"
                       ENVIRONMENT "LIKENESS_ASSIMP_MODELS=${LIKENESS_ASSIMP_MODELS}")
else()
  likeness_left_out(likeness_mesh_corpus "the mesh readers on Debian's assimp-testmodels"
                    DATA ${LIKENESS_ASSIMP_MODELS} ABOUT "the assimp-testmodels package")
endif()
