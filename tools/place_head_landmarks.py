#!/usr/bin/env python3
"""Places the skin landmarks of all three catalogues (Rhine, Manhein, Helmer: 95 names) on the ICT Face
Model's mean head and on the MakeHuman default head, and writes a likeness-skin-landmarks/1 file.

Usage: tools/place_head_landmarks.py ict|makehuman HEAD.obj OUT.json [ASSETS [DEBUG]]
  ict:       ict-face-model/head-neutral.obj  -> assets/templates/ict-head-landmarks.json
  makehuman: makehuman-head/head.obj          -> assets/templates/makehuman-head-landmarks.json

Both meshes are in mm with +Y up, +Z anterior and +X the subject's left, so the transform x_t = R x + t
(scale 1) only levels and moves the head:
  * origin: the midpoint of the two ear openings (the deepest point of the concha just behind the
    tragus, found on the mesh; the ears are symmetric about x = 0);
  * pitch R about X: the Frankfurt horizontal level, from porion (3 mm above the ear opening) to the
    skin orbitale, 16 mm below the centre of the eye (the infraorbital margin) on the front of the face.
Anchors: for ICT the Multi-PIE 68 vertex indices of its README (eye corners, mouth corners, stomion)
and its eyeball centres; for MakeHuman the eye corners, mouth corners and stomion read off front
renders with a 5 mm grid; for both the gonion (template frame) read off side renders;
the midline points (glabella, nasion, pronasale, subnasale, labiomental fold, pogonion, menton, vertex,
opisthocranion) come from the midline profile of the mesh.

Each landmark is the skin point a dowel on its bone would meet, perpendicular to the bone. The rule
gives its footprint in the template frame (heights and widths from the anchors and soft-tissue anatomy:
supraorbital margin 17 mm above the eye centre, infraorbital margin 16 mm below it, lower cheekbone
border 38 mm below, frontal eminences 32 mm above the supraorbital margin, nasal bones 45 % of the
nasion-pronasale height, molar roots 14 mm above and 16 mm below stomion, upper second molar 48 mm in
front of the ears, ...), cast onto the mesh along the direction the bone faces there: front rays (+Z,
from inside the head) for the face, side rays (+-X, from the midline) for the lateral points, a
horizontal ray out of the nose for its side wall, and rays down and out of the jaw for menton,
gnathion and the lower border of the mandible. The outermost hit is the skin. Bilateral points use the
same rule mirrored in X. A name shared by catalogues (glabella, nasion, gonion, lateral-orbit,
zygomatic-arch) is one point, placed by Rhine's description; names of different catalogues for the
same bone (end-of-nasals / end-of-nasal, supra-m2 / posterior-maxilla, supraglenoid / root-of-zygoma,
...) get the same point. Positions are written in the mesh frame with the transform recorded.
Optional 5th argument: a path prefix for debug copies (the mesh and the points in the template frame).
"""
import json, math, sys

# ---------------------------------------------------------------- mesh and rays


def load_obj(path):
    V, F = [], []
    for line in open(path):
        if line.startswith('v '):
            V.append(tuple(map(float, line.split()[1:4])))
        elif line.startswith('f '):
            f = [int(t.split('/')[0]) - 1 for t in line.split()[1:]]
            F += [(f[0], f[k], f[k + 1]) for k in range(1, len(f) - 1)]
    return V, F


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def add(a, b): return (a[0] + b[0], a[1] + b[1], a[2] + b[2])
def mul(s, a): return (s * a[0], s * a[1], s * a[2])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def unit(a): return mul(1.0 / math.sqrt(dot(a, a)), a)


class Mesh:
    def __init__(self, V, F):
        self.V, self.F = V, F
        self.tri = []
        for f in F:
            p0, p1, p2 = V[f[0]], V[f[1]], V[f[2]]
            c = mul(1 / 3, add(add(p0, p1), p2))
            r = max(math.sqrt(dot(sub(p, c), sub(p, c))) for p in (p0, p1, p2))
            self.tri.append((p0, sub(p1, p0), sub(p2, p0), c, r))

    def hits(self, o, d):
        d = unit(d)
        out = []
        for p0, e1, e2, c, r in self.tri:
            oc = sub(c, o)
            along = dot(oc, d)
            if along < -r or dot(oc, oc) - along * along > r * r: continue
            pv = cross(d, e2); det = dot(e1, pv)
            if abs(det) < 1e-12: continue
            tv = sub(o, p0); u = dot(tv, pv) / det
            if u < -1e-9 or u > 1 + 1e-9: continue
            qv = cross(tv, e1); v = dot(d, qv) / det
            if v < -1e-9 or u + v > 1 + 1e-9: continue
            t = dot(e2, qv) / det
            if t > 0: out.append(t)
        return sorted(out)

    def outermost(self, o, d, what='', reach=1e9, first=False):
        """The last hit of the ray o + t d within 0 < t < reach (the skin, for a ray from inside the head
        outwards), or the first hit (the exit from a thin part such as the nose) when `first`."""
        d = unit(d)
        h = [t for t in self.hits(o, d) if t < reach]
        if not h: raise SystemExit('rule ray for %s misses the mesh: %s %s' % (what, o, d))
        return add(o, mul(h[0] if first else h[-1], d))


# ---------------------------------------------------------------- the template frame


def pitch_matrix(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]  # positive: the face turns down


def apply(R, t, p): return tuple(sum(R[i][k] * p[k] for k in range(3)) + t[i] for i in range(3))


def inverse(R, t, q):
    d = sub(q, t)
    return tuple(sum(R[k][i] * d[k] for k in range(3)) for i in range(3))


# ---------------------------------------------------------------- the heads
# Per head, in the mesh's own frame (mm): the ear opening (left side), the centre of the left eye
# (pupil), the left eye corners and mouth corner; the rest comes from the mesh.

MULTIPIE = [int(i) for i in '''1225 1888 1052 367 1719 1722 2199 1447 966 3661 4390 3927 3924 2608 3272 4088 3443
 268 493 1914 2044 1401 3615 4240 4114 2734 2509 978 4527 4942 4857 1140 2075 1147 4269 3360 1507 1542 1537 1528
 1518 1511 3742 3751 3756 3721 3725 3732 5708 5695 2081 0 4275 6200 6213 6346 6461 5518 5957 5841 5702 5711 5533
 6216 6207 6470 5517 5966'''.split()]


def ict_anchors(V):
    mp = [V[i] for i in MULTIPIE]
    return {
        'ear': (64.6, 6.0, 10.0),        # deepest point of the concha behind the tragus (x 64.6..65.5 mm)
        'eye': (32.0, 36.2, 84.4),       # eyeball centre (README)
        'exo': mp[45], 'endo': mp[42],   # outer and inner corners of the left eye
        'lower_lid': mp[46],             # lower lid under the pupil
        'cheilion': mp[54],              # left mouth corner
        'stomion': mul(0.5, add(mp[62], mp[66])),
        # In the template frame: the jaw angle (read off side renders), the upper second molar's depth and
        # the alar crease's half-width (beside the alar base, Multi-PIE 35 at x 12.5 mm).
        'template': {'gonion': (0.0, -62.0, 8.0), 'z_m2': 48.0, 'alar_x': 19.0},
    }


def makehuman_anchors(V):
    # Read off a front render with a 5 mm grid (eye slits, mouth corners); depths from front rays on the
    # mesh (the eye sockets are deep pockets: the eye centre is put 1 mm behind the outer corner, as on ICT);
    # the ear opening is the concha's deepest point.
    return {
        'ear': (64.6, 708.0, 49.0),
        'eye': (28.4, 734.5, 126.0),
        'exo': (40.8, 734.0, 127.0), 'endo': (16.3, 734.5, 133.0),
        'lower_lid': (28.4, 731.5, 131.0),
        'cheilion': (21.0, 669.0, 140.3),
        'stomion': (0.0, 669.0, 149.0),
        'template': {'gonion': (0.0, -62.0, 8.0), 'z_m2': 48.0, 'alar_x': 17.0},
    }


HEADS = {'ict': ('head-neutral.obj', ict_anchors, 'ICT Face Model Light mean head (ict-face-model/head-neutral.obj, '
                 'MIT, USC ICT)'),
         'makehuman': ('head.obj', makehuman_anchors, 'MakeHuman default adult head (makehuman-head/head.obj, CC0)')}


# ---------------------------------------------------------------- placement


def place(mesh, A):
    """Returns [(name, point in the template frame)] for all 95 names, and the profile heights used."""
    M = mesh
    eye, exo, endo = A['eye'], A['exo'], A['endo']
    ex, ey = eye[0], eye[1]

    def front(x, y, what=''):
        # From inside the head, (x, y, 0), forwards: the face.
        return M.outermost((x, y, 0.0), (0.0, 0.0, 1.0), what)

    def az(sg, y, deg, zc, what='', first=False):
        # From (0, y, zc), inside the face, outwards at azimuth deg from +Z towards the side sg.
        a = math.radians(deg)
        return M.outermost((0.0, y, zc), (sg * math.sin(a), 0.0, math.cos(a)), what, reach=150.0, first=first)

    def side(sg, y, z, what=''):
        # From the midline outwards to the side sg (+1 the subject's left).
        return M.outermost((0.0, y, z), (sg, 0.0, 0.0), what, reach=150.0)

    def down(o, d, what=''):
        # From inside the jaw outwards along d, within 45 mm (the shoulders lie beyond).
        return M.outermost(o, d, what, reach=45.0)

    # Midline profile: the front of the face at x = 0, every 1 mm from the chin to the crown.
    prof = {}
    for y in range(-110, 100):
        h = M.hits((0.0, float(y), 0.0), (0, 0, 1))
        if h: prof[y] = h[-1]
    def pmax(lo, hi): return max((y for y in prof if lo <= y <= hi), key=lambda y: prof[y])
    def pmin(lo, hi): return min((y for y in prof if lo <= y <= hi), key=lambda y: prof[y])
    y_prn = pmax(ey - 60, ey - 10)                               # pronasale
    y_n = pmin(ey - 10, ey + 20)                                 # soft-tissue nasion
    y_g = pmax(y_n + 8, y_n + 18)                                # glabella, between the brows
    y_st = A['stomion'][1]
    ys = [y for y in range(y_prn - 18, y_prn - 3) if y in prof and y + 1 in prof]
    y_sn = max(ys, key=lambda y: prof[y + 1] - prof[y]) + 0.5    # subnasale: the step under the columella
    y_li = pmax(y_st - 15, y_st - 3)                             # labrale inferius
    y_b = pmin(y_li - 18, y_li - 3)                              # labiomental fold
    # Menton: the lowest point of the chin, on a downward ray 10 mm behind the chin's front.
    me = down((0.0, y_b, prof[y_b] - 10.0), (0, -1, 0), 'menton')
    mid = int(round((y_b + me[1]) / 2))
    y_pg = pmax(mid - 4, mid + 4)                                # soft-tissue pogonion, between fold and menton
    z_pg = prof[y_pg]
    # Vertex and opisthocranion: the top and the back of the midline section.
    top = max((M.outermost((0.0, 0.0, float(z)), (0, 1, 0), 'vertex') for z in range(-60, 41, 2)),
              key=lambda p: p[1])
    back = min((M.outermost((0.0, float(y), 0.0), (0, 0, -1), 'opisthocranion') for y in range(10, 90, 2)),
               key=lambda p: p[2])

    nose_len = y_n - y_prn
    pts = {}
    # ---- midline
    pts['glabella'] = front(0, y_g, what='glabella')
    pts['supraglabella'] = front(0, y_g + 13, what='supraglabella')
    pts['ophryon'] = front(0, y_g + 8, what='ophryon')
    pts['nasion'] = front(0, y_n, what='nasion')
    pts['end-of-nasals'] = front(0, y_n - 0.45 * nose_len, what='end-of-nasals')  # nasal bones: 45 % of the nose
    pts['end-of-nasal'] = pts['end-of-nasals']
    pts['nasal-bone'] = front(0, y_n - 0.22 * nose_len, what='nasal-bone')
    pts['subnasale'] = front(0, y_sn - 2.0, what='subnasale')
    y_mph = y_st + 0.55 * (y_sn - y_st)                          # over the middle of the maxilla's alveolus
    pts['mid-philtrum'] = front(0, y_mph, what='mid-philtrum')
    pts['upper-lip'] = front(0, y_mph - 2.0, what='upper-lip')
    pts['upper-lip-margin'] = front(0, y_st + 0.3 * (y_sn - y_st), what='upper-lip-margin')  # prosthion
    pts['lower-lip-margin'] = front(0, y_st - 0.3 * (y_st - y_b), what='lower-lip-margin')   # infradentale
    pts['lower-lip'] = front(0, y_st - 0.55 * (y_st - y_b), what='lower-lip')
    pts['chin-lip-fold'] = front(0, y_b, what='chin-lip-fold')
    pts['labiomental'] = pts['chin-lip-fold']
    pts['mental-eminence'] = front(0, y_pg, what='mental-eminence')
    pts['pogonion'] = pts['mental-eminence']
    pts['beneath-chin'] = me
    gn = down((0.0, (y_pg + me[1]) / 2 + 10, z_pg - 20), (0.0, -0.7071, 0.7071), 'gnathion')
    pts['gnathion'] = gn
    # Forehead: the supraorbital margins 17 mm above the eye centres, the frontal eminences 32 mm above them.
    y_so = ey + 17.0
    y_fe = y_so + 32.0
    pts['metopion'] = front(0, y_fe, what='metopion')
    pts['trichion'] = front(0, y_n + 62.0, what='trichion')
    pts['vertex'] = top
    pts['opisthocranion'] = back

    # ---- bilateral, subject's left (+X); mirrored below
    y_io = ey - 16.0                                             # infraorbital margin
    y_zyg = ey - 38.0                                            # lower border of the cheekbone
    z_m2, z_m1 = A['z_m2'], A['z_m2'] + 11.0                     # upper/lower second and first molars
    y_up_alv = y_st + 14.0                                       # over the upper molar roots
    y_lo_alv = y_st - 16.0                                       # over the lower molar roots
    go = A['gonion']
    z_dorsum = prof[int(round(y_n - 0.25 * nose_len))]
    def bil(g):
        p = {}
        p['frontal-eminence'] = front(g * ex * 0.95, y_fe, what='frontal-eminence')
        p['supraorbital'] = front(g * ex, y_so, what='supraorbital')
        p['medial-supraorbital'] = front(g * (endo[0] + 5.0), y_so - 1.0, what='medial-supraorbital')
        p['lateral-forehead'] = front(g * (exo[0] - 4.0), y_so + 15.0, what='lateral-forehead')
        p['frontotemporale'] = front(g * (exo[0] + 4.0), y_so + 8.0, what='frontotemporale')
        p['suborbital'] = front(g * ex, y_io, what='suborbital')
        p['orbitale'] = front(g * (ex + 3.0), y_io - 1.5, what='orbitale')
        p['lateral-orbit'] = side(g, exo[1] - 10.0, exo[2] - 12.0, what='lateral-orbit')
        p['lateral-eye-orbit'] = side(g, exo[1], exo[2] - 10.0, what='lateral-eye-orbit')
        p['anterior-zygoma'] = front(g * (ex + 12.0), ey - 24.0, what='anterior-zygoma')
        p['lateral-zygomatic'] = side(g, ey - 22.0, exo[2] - 22.0, what='lateral-zygomatic')
        p['inferior-malar'] = front(g * (ex + 16.0), y_zyg, what='inferior-malar')
        p['zygomaxillare'] = front(g * (ex + 4.0), y_zyg + 2.0, what='zygomaxillare')
        p['zygomatic-arch'] = side(g, -4.0, 38.0, what='zygomatic-arch')
        p['supraglenoid'] = side(g, 5.0, 16.0, what='supraglenoid')
        p['root-of-zygoma'] = p['supraglenoid']
        p['temporalis'] = side(g, 28.0, 30.0, what='temporalis')
        p['euryon'] = max((side(g, float(y), float(z), what='euryon') for y in range(40, 81, 2)
                           for z in range(-40, 11, 5)), key=lambda q: abs(q[0]))
        # Nose: the side wall of the bony nose, from inside the nose outwards (the first exit).
        p['lateral-nasal'] = az(g, y_n - 0.25 * nose_len, 70, z_dorsum - 12.0, what='lateral-nasal', first=True)
        p['lateral-nostril'] = front(g * A['alar_x'], y_sn + 4.0, what='lateral-nostril')
        p['alare'] = p['lateral-nostril']
        # Teeth and jaw
        p['supracanine'] = front(g * 16.0, y_st + 13.0, what='supracanine')
        p['subcanine'] = front(g * 14.0, y_st - 13.0, what='subcanine')
        p['canine-fossa'] = front(g * 27.0, y_sn + 1.0, what='canine-fossa')
        p['supra-m2'] = side(g, y_up_alv, z_m2, what='supra-m2')
        p['posterior-maxilla'] = p['supra-m2']
        p['upper-first-molar'] = side(g, y_up_alv, z_m1, what='upper-first-molar')
        p['occlusal-line'] = side(g, y_st + 5.0, go[2] + 12.0, what='occlusal-line')
        p['sub-m2'] = side(g, y_lo_alv, z_m2, what='sub-m2')
        p['superior-mid-mandible'] = p['sub-m2']
        p['lower-first-molar'] = side(g, y_lo_alv, z_m1, what='lower-first-molar')
        p['mandibular'] = front(g * 25.0, y_lo_alv - 4.0, what='mandibular')
        p['gonion'] = side(g, go[1], go[2], what='gonion')
        p['midmandible'] = side(g, y_lo_alv - 4.0, (go[2] + gn[2]) / 2, what='midmandible')
        # The lower border of the body below the superior mid-mandible point: outwards and down.
        sm = p['sub-m2']
        p['inferior-mid-mandible'] = down((g * (abs(sm[0]) - 15.0), y_lo_alv, z_m2), (g * 0.5, -0.866, 0.0),
                                          'inferior-mid-mandible')
        p['midmasseter'] = side(g, (-10.0 + go[1]) / 2, go[2] + 15.0, what='midmasseter')
        return p

    L, R = bil(1), bil(-1)
    for k in L:
        pts[k + '-l'] = L[k]
        pts[k + '-r'] = R[k]
    heights = dict(pronasale=y_prn, nasion=y_n, glabella=y_g, stomion=y_st, subnasale=y_sn, pogonion=y_pg,
                   labiomental=y_b, menton=me[1])
    return pts, heights


def catalogue_order(assets):
    names = []
    for c in ('rhine', 'manhein', 'helmer'):
        for l in json.load(open('%s/landmarks/%s.json' % (assets, c)))['landmarks']:
            if l['name'] not in names: names.append(l['name'])
    return names


if __name__ == '__main__':
    which, src, out = sys.argv[1], sys.argv[2], sys.argv[3]
    meshname, anchors_of, what = HEADS[which]
    V, F = load_obj(src)
    if which == 'ict': V, F = V[:11248], [f for f in F if max(f) < 11248]
    A = anchors_of(V)
    ear = A['ear']
    # Orbitale: the front of the face 16 mm below the eye centre; porion 3 mm above the ear opening.
    raw = Mesh(V, F)
    orb = raw.outermost((A['eye'][0], A['eye'][1] - 16.0, A['eye'][2] - 40.0), (0, 0, 1), 'orbitale (frame)')
    por = (ear[0], ear[1] + 3.0, ear[2])
    pitch = math.degrees(math.atan2(orb[1] - por[1], orb[2] - por[2]))
    R = pitch_matrix(pitch)
    origin = (0.0, ear[1], ear[2])
    t = tuple(-x for x in apply(R, (0, 0, 0), origin))
    VT = [apply(R, t, v) for v in V]
    AT = {k: apply(R, t, v) for k, v in A.items() if k != 'template'}
    AT.update(A['template'])
    pts, heights = place(Mesh(VT, F), AT)
    names = catalogue_order(sys.argv[4] if len(sys.argv) > 4 else 'assets')
    missing = [n for n in names if n not in pts]
    if missing: raise SystemExit('not placed: ' + ', '.join(missing))
    sys.stderr.write('pitch %.2f deg (face down), origin %s; heights %s\n' %
                     (pitch, origin, ', '.join('%s %.1f' % kv for kv in heights.items())))
    rows = ',\n'.join('  {"name": "%s", "position": [%.4f, %.4f, %.4f]}' % ((n,) + inverse(R, t, pts[n]))
                      for n in names)
    rot = ', '.join('[%s]' % ', '.join('%.12f' % x for x in r) for r in R)
    note = ('%s; all 95 names of the rhine, manhein and helmer catalogues placed by tools/place_head_landmarks.py '
            '(rule rays in the template frame from the mesh\'s midline profile and %s); transform: scale 1 (mm), '
            'pitched %.2f deg face down so porion-orbitale is level, origin at the midpoint of the ear openings '
            '(%.1f, %.1f, %.1f in the mesh); checked by eye on renders from the front, both sides and three-quarter'
            % (what, 'the Multi-PIE 68 vertices of its README' if which == 'ict' else 'eye and mouth corners read off '
               'front renders', pitch, origin[0], origin[1], origin[2]))
    with open(out, 'w') as o:
        o.write('{\n "format": "likeness-skin-landmarks/1",\n "mesh": "%s",\n "units": "mm",\n' % meshname)
        o.write(' "note": %s,\n' % json.dumps(note))
        o.write(' "transform": {"scale": 1.0, "rotation": [%s], "translation": [%.6f, %.6f, %.6f]},\n' % ((rot,) + t))
        o.write(' "landmarks": [\n' + rows + '\n ]\n}\n')
    # Debug copies in the template frame (for renders): the mesh and the points.
    if len(sys.argv) > 5:
        dbg = sys.argv[5]
        with open(dbg + '.obj', 'w') as o:
            for v in VT: o.write('v %.4f %.4f %.4f\n' % v)
            for f in F: o.write('f %d %d %d\n' % (f[0] + 1, f[1] + 1, f[2] + 1))
        json.dump({n: pts[n] for n in names}, open(dbg + '.json', 'w'))
