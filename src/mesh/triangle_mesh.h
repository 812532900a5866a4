#pragma once
// The triangle mesh every module exchanges: positions in mm, optional per-vertex normals, (u,v)
// surface parameters and colours, and triangles as vertex-index triples.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace likeness::mesh {

struct AxisBox {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

    void extend(const Vec3& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    Vec3 size() const { return max - min; }
    bool empty() const { return !(min.x() <= max.x()); }
};

// An 8-bit (red, green, blue) colour.
using Rgb8 = std::array<std::uint8_t, 3>;

// A named value per vertex (a face's predicted SD, mm): a PLY float property, a glTF "_NAME" attribute.
struct VertexScalar {
    std::string name;  // lower-case letters, digits and '_'
    std::vector<float> values;
};

struct TriangleMesh {
    std::vector<Vec3> positions;          // #V, mm
    std::vector<Vec3> normals;            // #V unit normals, or empty
    std::vector<Vec2> uvs;                // #V surface parameters (u,v), or empty
    std::vector<Rgb8> colors;             // #V vertex colours (e.g. a heat map), or empty
    std::vector<VertexScalar> scalars;    // each #V values
    std::vector<Eigen::Vector3i> faces;   // #F, counter-clockwise seen from outside

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t faceCount() const { return faces.size(); }

    AxisBox bounds() const;
    // Sum of triangle areas, mm².
    double area() const;
    // Signed enclosed volume (divergence theorem), mm³; positive for an outward-oriented closed mesh.
    double signedVolume() const;
    // Replaces `normals` with area-weighted face-normal averages (unit length; zero where undefined).
    void computeVertexNormals();
    // Checks indices are in range and arrays have matching sizes; throws Error with `context` otherwise.
    void validate(const std::string& context) const;
    // Throws Error("<path>: vertex N is not finite ...; nothing was written") unless every position is
    // finite: what each writer checks first, so no file holds an infinite or NaN coordinate.
    void requireFiniteForWriting(const std::string& path) const;
};

}  // namespace likeness::mesh
