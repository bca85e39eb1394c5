#!/usr/bin/env python3
"""Writes the leanguard_*.xodr test files: one small OpenDRIVE file per feature.

The x, y, hdg of every geometry record are computed here with mpmath (30-digit quadrature of
the heading for spirals, of the speed for poly3), independently of the C++ library, so that
each file is a trustworthy oracle of its own geometry. Re-run after editing: python3 this.py
"""
import mpmath as mp

mp.mp.dps = 30
HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n<OpenDRIVE>\n    <header revMajor="1" revMinor="{minor}" name="{name}"/>\n'


def fmt(v):
    return "%.17g" % float(v)


def advance(pose, length, shape):
    """End pose of a geometry started at pose = (x, y, hdg)."""
    x, y, h = pose
    kind = shape[0]
    if kind == "line":
        return x + length * mp.cos(h), y + length * mp.sin(h), h
    if kind in ("arc", "spiral"):
        k0 = shape[1]
        k1 = shape[1] if kind == "arc" else shape[2]
        c = (k1 - k0) / length
        head = lambda u: h + k0 * u + c * u * u / 2
        return (x + mp.quad(lambda u: mp.cos(head(u)), [0, length]),
                y + mp.quad(lambda u: mp.sin(head(u)), [0, length]), head(length))
    if kind == "poly3":
        a, b, cc, d = shape[1:]
        dv = lambda u: b + 2 * cc * u + 3 * d * u * u
        arc = lambda U: mp.quad(lambda u: mp.sqrt(1 + dv(u) ** 2), [0, U])
        U = mp.findroot(lambda U: arc(U) - length, length)
        v = a + b * U + cc * U ** 2 + d * U ** 3
        return (x + mp.cos(h) * U - mp.sin(h) * v, y + mp.sin(h) * U + mp.cos(h) * v,
                h + mp.atan(dv(U)))
    if kind == "paramPoly3":
        au, bu, cu, du, av, bv, cv, dv, normalized = shape[1:]
        p = 1 if normalized else length
        u = au + bu * p + cu * p ** 2 + du * p ** 3
        v = av + bv * p + cv * p ** 2 + dv * p ** 3
        u1 = bu + 2 * cu * p + 3 * du * p ** 2
        v1 = bv + 2 * cv * p + 3 * dv * p ** 2
        return (x + mp.cos(h) * u - mp.sin(h) * v, y + mp.sin(h) * u + mp.cos(h) * v,
                h + mp.atan2(v1, u1))
    raise ValueError(kind)


def shape_xml(shape):
    kind = shape[0]
    if kind == "line":
        return "<line/>"
    if kind == "arc":
        return '<arc curvature="%s"/>' % fmt(shape[1])
    if kind == "spiral":
        return '<spiral curvStart="%s" curvEnd="%s"/>' % (fmt(shape[1]), fmt(shape[2]))
    if kind == "poly3":
        return '<poly3 a="%s" b="%s" c="%s" d="%s"/>' % tuple(fmt(v) for v in shape[1:])
    au, bu, cu, du, av, bv, cv, dv, normalized = shape[1:]
    return ('<paramPoly3 aU="%s" bU="%s" cU="%s" dU="%s" aV="%s" bV="%s" cV="%s" dV="%s" '
            'pRange="%s"/>' % (tuple(fmt(v) for v in (au, bu, cu, du, av, bv, cv, dv)) +
                               ("normalized" if normalized else "arcLength",)))


def plan_view(start, records):
    pose = tuple(mp.mpf(v) for v in start)
    s = mp.mpf(0)
    lines = ["        <planView>"]
    for length, shape in records:
        lines.append('            <geometry s="%s" x="%s" y="%s" hdg="%s" length="%s">' %
                     (fmt(s), fmt(pose[0]), fmt(pose[1]), fmt(pose[2]), fmt(length)))
        lines.append("                " + shape_xml(shape))
        lines.append("            </geometry>")
        pose = advance(pose, mp.mpf(length), shape)
        s += length
    lines.append("        </planView>")
    return "\n".join(lines) + "\n", s


def lanes(right_widths, left_widths=(3.5,), extra_right="", lane_offset="", sections=None):
    def lane(i, w, extra=""):
        return ('                    <lane id="%d" type="driving" level="false">\n'
                '                        <width sOffset="0" a="%s" b="0" c="0" d="0"/>\n%s'
                '                    </lane>\n' % (i, fmt(w), extra))
    if sections is None:
        body = "                <left>\n"
        for i, w in reversed(list(enumerate(left_widths, 1))):
            body += lane(i, w)
        body += '                </left>\n                <center>\n                    <lane id="0" type="none" level="false"/>\n                </center>\n                <right>\n'
        for i, w in enumerate(right_widths, 1):
            body += lane(-i, w, extra_right if i == 1 else "")
        body += "                </right>\n"
        sections = [("0", body)]
    out = "        <lanes>\n" + lane_offset
    for s, body in sections:
        out += '            <laneSection s="%s">\n%s            </laneSection>\n' % (s, body)
    return out + "        </lanes>\n"


def road(rid, start, records, extra="", lane_xml=None, link=""):
    pv, length = plan_view(start, records)
    return ('    <road name="%s" id="%s" junction="-1" length="%s">\n        <link>%s</link>\n' %
            (rid, rid, fmt(length), link) + pv + extra + (lane_xml or lanes((3.5,))) + "    </road>\n")


def write(name, minor, body):
    with open(name, "w") as f:
        f.write(HEADER.format(minor=minor, name=name) + body + "</OpenDRIVE>\n")


# Spirals between lines and arcs, left and right, curvature through zero (OpenDRIVE 1.4).
write("leanguard_spirals.xodr", 4, road("1", (10, -5, 0.3), [
    (50, ("line",)), (30, ("spiral", 0, mp.mpf(1) / 40)), (40, ("arc", mp.mpf(1) / 40)),
    (50, ("spiral", mp.mpf(1) / 40, -mp.mpf(1) / 60)), (60, ("arc", -mp.mpf(1) / 60)),
    (25, ("spiral", -mp.mpf(1) / 60, 0)), (30, ("line",))]))

# A 15 m radius hairpin (tightest bend of the tests) in the 1.5 form.
write("leanguard_tight_arc.xodr", 5, road("1", (0, 0, 0), [
    (40, ("line",)), (mp.pi * 15, ("arc", mp.mpf(1) / 15)), (40, ("line",))]))

# Deprecated poly3 (still in 1.4-1.5 files); the second one starts along the first one's end
# tangent (hdg carries the turn, v'(0) = 0) so the line stays tangent-continuous.
write("leanguard_poly3.xodr", 4, road("1", (0, 0, 0), [
    (20, ("line",)), (40, ("poly3", 0, 0, 0.004, -0.00003)), (30, ("poly3", 0, 0, -0.002, 0.00002)),
    (20, ("line",))]))

# paramPoly3 in both parameter ranges, including one whose parametric speed is not 1 (1.6).
write("leanguard_parampoly3.xodr", 6, road("1", (100, 200, -1.0), [
    (30, ("paramPoly3", 0, 30, -0.5, 0.1, 0, 0, 4.0, -1.2, True)),
    (25, ("paramPoly3", 0, 1.0, 0.001, 0, 0, 0, -0.006, 0.0001, False)),
    (20, ("paramPoly3", 0, 0.9, 0.004, 0, 0, 0, 0.003, -0.0001, False)),
    (15, ("line",))]))

# Superelevation ramping into a banked left arc and out again (1.7).
superelevation = """        <lateralProfile>
            <superelevation s="0" a="0" b="0" c="0" d="0"/>
            <superelevation s="80" a="0" b="0" c="-0.00012" d="1.6e-6"/>
            <superelevation s="130" a="-0.1" b="0" c="0" d="0"/>
            <superelevation s="230" a="-0.1" b="0" c="0.00012" d="-1.6e-6"/>
            <superelevation s="280" a="0" b="0" c="0" d="0"/>
        </lateralProfile>
"""
write("leanguard_superelevation.xodr", 7, road("1", (0, 0, 0), [
    (100, ("line",)), (150, ("arc", mp.mpf(1) / 70)), (100, ("line",))], extra=superelevation))

# Lane material friction with a wet patch, in two lane sections (1.8), lane -1 of three.
def friction_section(materials):
    mats = "".join('                        <material sOffset="%s" friction="%s" surface="asphalt"/>\n'
                   % m for m in materials)
    return ('                <center>\n                    <lane id="0" type="none" level="false"/>\n                </center>\n'
            '                <right>\n'
            '                    <lane id="-1" type="driving" level="false">\n'
            '                        <width sOffset="0" a="3.5" b="0" c="0" d="0"/>\n' + mats +
            '                    </lane>\n                </right>\n')
write("leanguard_friction.xodr", 8, road("1", (0, 0, 0), [(300, ("line",))], lane_xml=lanes(
    (), sections=[("0", friction_section([("0", "0.9"), ("80", "0.35"), ("120", "0.9")])),
                  ("200", friction_section([("0", "0.6")]))])))

# laneOffset and lane widths varying along s; the driving lane is -2.
lane_sections = [("0", """                <center>
                    <lane id="0" type="none" level="false"/>
                </center>
                <right>
                    <lane id="-1" type="driving" level="false">
                        <width sOffset="0" a="3.0" b="0.005" c="0" d="0"/>
                    </lane>
                    <lane id="-2" type="driving" level="false">
                        <width sOffset="0" a="3.25" b="0" c="0" d="0"/>
                        <width sOffset="60" a="3.25" b="0" c="0.0003" d="-2e-6"/>
                    </lane>
                </right>
"""), ("100", """                <center>
                    <lane id="0" type="none" level="false"/>
                </center>
                <right>
                    <lane id="-1" type="driving" level="false">
                        <width sOffset="0" a="3.5" b="0" c="0" d="0"/>
                    </lane>
                    <lane id="-2" type="driving" level="false">
                        <width sOffset="0" a="3.75" b="0" c="0" d="0"/>
                    </lane>
                </right>
""")]
lane_offset = ('            <laneOffset s="0" a="0.5" b="0" c="0" d="0"/>\n'
               '            <laneOffset s="50" a="0.5" b="0" c="-0.0004" d="0"/>\n')
write("leanguard_lanes.xodr", 6, road("1", (0, 0, 0), [(40, ("line",)), (110, ("arc", -mp.mpf(1) / 90))],
      lane_xml=lanes((), lane_offset=lane_offset, sections=lane_sections)))

# Elevation (grade) and road-type speed limits (1.5).
elevation = """        <type s="0" type="rural"><speed max="80" unit="km/h"/></type>
        <type s="120" type="rural"><speed max="13.5" unit="m/s"/></type>
        <elevationProfile>
            <elevation s="0" a="100" b="0.04" c="0" d="0"/>
            <elevation s="100" a="104" b="0.04" c="-0.0004" d="0"/>
            <elevation s="200" a="104" b="-0.04" c="0" d="0"/>
        </elevationProfile>
"""
write("leanguard_elevation_speed.xodr", 5, road("1", (0, 0, 0), [(250, ("line",))], extra=elevation))

# Three roads linked end to end: by successor (10 -> 11) and by predecessor (11 -> 12).
p = (0, 0, 0.5)
r10 = [(60, ("line",)), (40, ("spiral", 0, mp.mpf(1) / 50))]
pose = tuple(mp.mpf(v) for v in p)
for length, shape in r10:
    pose = advance(pose, mp.mpf(length), shape)
r11 = [(80, ("arc", mp.mpf(1) / 50)), (40, ("spiral", mp.mpf(1) / 50, 0))]
pose11 = pose
for length, shape in r11:
    pose = advance(pose, mp.mpf(length), shape)
r12 = [(70, ("line",))]
write("leanguard_chain.xodr", 6,
      road("10", p, r10, link='<successor elementType="road" elementId="11" contactPoint="start"/>') +
      road("11", pose11, r11) +
      road("12", pose, r12, link='<predecessor elementType="road" elementId="11" contactPoint="end"/>'))
