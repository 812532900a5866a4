#!/usr/bin/env python3
"""Places the skin landmarks of the default template on CGAL's sample head (Debian libcgal-demo,
data/meshes/head.off) and writes assets/templates/cgal-head-landmarks.json.

Usage: tools/place_cgal_landmarks.py HEAD.off OUT.json

The head's frame (source units): +y up, the face towards -x, z across. The template frame (mm): +Y up,
+Z anterior, +X the subject's left, origin between the ears. The transform x_t = s R x + t:
  * R0 maps (x, y, z) -> (z, y, -x) (a rotation: the face to +Z), then a pitch of 16 deg about X
    (face down) so the soft-tissue nasion-pogonion line is vertical (facial angle 90 deg); the mesh
    as modelled looks up.
  * s = 17 mm per unit: vertex-menton 228 mm, head breadth 155 mm, glabella-opisthocranion 196 mm,
    all near adult means (the mesh is stylised; 17 suits all three within a few per cent).
  * t puts the origin between the ears: source (1.2, 11.0, 0), the centre of the lateral bulge
    (the ears are not modelled) at the level of the nose root.
Each landmark is a rule point in the template frame projected onto the mesh along a fixed ray:
front rays (-Z) for the face, side rays (-X/+X) for the lateral points, a ray from below for
beneath-chin and rays from inside the face (origin (0, y, 55)) outward at an azimuth for cheek points.
Heights come from the midline profile (nose tip y -37, subnasale -49, stomion -72, eye slits -5..9);
the mesh has no brow ridge, so glabella and nasion follow the eye level. Bilateral points use
the same rule mirrored in X and are snapped to the mesh by the ray. Positions are written in the
source frame with the transform recorded. Rendered and checked from the front, both sides and
three-quarter views.
"""
import json, math, sys

S = 17.0
PITCH = math.radians(16.0)
EAR = (1.2, 11.0, 0.0)

def load(path):
    lines = [l for l in open(path).read().split('\n') if l.strip() and not l.startswith('#')]
    nv, nf, _ = map(int, lines[1].split())
    V = [tuple(map(float, lines[2 + i].split()[:3])) for i in range(nv)]
    F = []
    for i in range(nf):
        f = list(map(int, lines[2 + nv + i].split()))[1:]
        F += [(f[0], f[k], f[k + 1]) for k in range(1, len(f) - 1)]
    return V, F

c, s = math.cos(PITCH), math.sin(PITCH)
R0 = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]
RX = [[1, 0, 0], [0, c, -s], [0, s, c]]
R = [[sum(RX[i][k] * R0[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
T = [-S * sum(R[i][k] * EAR[k] for k in range(3)) for i in range(3)]

def fwd(p): return tuple(S * sum(R[i][k] * p[k] for k in range(3)) + T[i] for i in range(3))
def inv(q):
    d = [(q[i] - T[i]) / S for i in range(3)]
    return tuple(sum(R[k][i] * d[k] for k in range(3)) for i in range(3))
def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

def hits(o, d):
    out = []
    for f in F:
        p0, p1, p2 = VT[f[0]], VT[f[1]], VT[f[2]]
        e1, e2 = sub(p1, p0), sub(p2, p0)
        pv = cross(d, e2); det = dot(e1, pv)
        if abs(det) < 1e-12: continue
        tv = sub(o, p0); u = dot(tv, pv) / det
        if u < 0 or u > 1: continue
        qv = cross(tv, e1); v = dot(d, qv) / det
        if v < 0 or u + v > 1: continue
        t = dot(e2, qv) / det
        if t > 0: out.append(t)
    return sorted(out)

def along(o, d, outermost=False):
    h = hits(o, d)
    if not h: raise SystemExit('rule ray %s %s misses the mesh' % (o, d))
    t = h[-1] if outermost else h[0]
    return tuple(o[i] + t * d[i] for i in range(3))

def front(x, y): return along((x, y, 400), (0, 0, -1))
def side(sg, y, z): return along((sg * 400, y, z), (-sg, 0, 0))
def below(x, z): return along((x, -400, z), (0, 1, 0))
def az(sg, y, a, zc=55):
    a = math.radians(a)
    return along((0, y, zc), (sg * math.sin(a), 0, math.cos(a)), outermost=True)

MIDLINE = [('supraglabella', lambda: front(0, 38.6)), ('glabella', lambda: front(0, 24.8)),
           ('nasion', lambda: front(0, 11.0)), ('end-of-nasals', lambda: front(0, -11.0)),
           ('mid-philtrum', lambda: front(0, -55.1)), ('upper-lip-margin', lambda: front(0, -61.6)),
           ('lower-lip-margin', lambda: front(0, -79.0)), ('chin-lip-fold', lambda: front(0, -91.9)),
           ('mental-eminence', lambda: front(0, -106.6)), ('beneath-chin', lambda: below(0, 90.1))]
BILATERAL = [('frontal-eminence', lambda g: front(g * 29.4, 41.4)), ('supraorbital', lambda g: front(g * 33.1, 15.6)),
             ('suborbital', lambda g: front(g * 34.0, -12.9)), ('inferior-malar', lambda g: az(g, -34.9, 38)),
             ('lateral-orbit', lambda g: az(g, 1.8, 64)), ('zygomatic-arch', lambda g: side(g, -7.4, 41.4)),
             ('supraglenoid', lambda g: side(g, 7.4, 11.0)), ('gonion', lambda g: side(g, -87.3, 9.2)),
             ('supra-m2', lambda g: side(g, -57.0, 55.0)), ('occlusal-line', lambda g: side(g, -70.8, 28.0)),
             ('sub-m2', lambda g: side(g, -87.3, 50.0))]

if __name__ == '__main__':
    V, F = load(sys.argv[1])
    VT = [fwd(v) for v in V]
    pts = [(n, f()) for n, f in MIDLINE]
    for n, f in BILATERAL:
        pts += [(n + '-l', f(1)), (n + '-r', f(-1))]
    rows = ',\n'.join('  {"name": "%s", "position": [%.5f, %.5f, %.5f]}' % ((n,) + inv(p)) for n, p in pts)
    rot = ', '.join('[%s]' % ', '.join(repr(x) for x in r) for r in R)
    with open(sys.argv[2], 'w') as out:
        out.write('{\n "format": "likeness-skin-landmarks/1",\n "mesh": "head.off",\n "units": "source",\n')
        out.write(' "note": "CGAL sample head (Debian libcgal-demo data/meshes/head.off); placed by '
                  'tools/place_cgal_landmarks.py; transform: 17 mm per unit, face to +Z, pitched 16 deg down, '
                  'origin between the ears",\n')
        out.write(' "transform": {"scale": %r, "rotation": [%s], "translation": [%r, %r, %r]},\n' % ((S, rot) + tuple(T)))
        out.write(' "landmarks": [\n' + rows + '\n ]\n}\n')
