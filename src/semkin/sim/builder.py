"""Scene spec -> MJCF of the whole workcell: table, robot description, objects, cameras, lights.

Every object body has its origin at the centre of its bottom face (as scene poses and the
world-state export use). Geom names are ``<object id>/<part>``; body names are the object ids.
Geom group 0 = world and objects, 2 = robot, 3 = the convex collision parts of ``mesh`` objects
(not rendered: the cameras see their visual mesh, group 0, which does not collide).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from semkin.core.palette import HOLE_RGB, TABLE_RGB, resolve_color
from semkin.robot.description import DEFAULT_ROBOT, RobotDescription
from semkin.sim.meshes import collision_parts, visual_mesh
from semkin.sim.scene_file import (
    TABLE_X,
    TABLE_Y,
    CircleLayout,
    GridLayout,
    SceneObject,
    SceneSpec,
    hole_centres,
    seated_peg_id,
)

#: kg/m^3 per kind (light wood/plastic); plates and containers are heavier so a push moves what is meant.
DENSITY = {"box": 600.0, "cylinder": 600.0, "sphere": 600.0, "rod": 700.0, "peg": 700.0,
           "plate": 1500.0, "bowl": 1200.0, "tray": 1200.0, "mesh": 700.0, "screen": 1500.0}
BOARD_BASE_M = 0.004
BUTTON_STROKE_M = 0.008
BUTTON_CAP_H_M = 0.012
BUTTON_SPRING_NPM = 600.0
WALL_M = 0.006
#: Contact of what can roll (a ball, a lying rod): torsional and rolling friction, so it comes to rest.
ROLLING_CONTACT = 'condim="6" friction="0.9 0.01 0.002"'
#: A screen: a dark bezel around a bright display that shows the object's ``text`` (an emissive texture:
#: lit from inside, as bright under any light). A box's or plate's ``text`` is printed on its top face.
SCREEN_BEZEL_RGB = (0.03, 0.03, 0.035)
SCREEN_BEZEL_M = 0.012
SCREEN_EMISSION = 0.9
PRINT_MARGIN_M = 0.003
#: Texture pixels per metre of display (legible in the texture; the camera resolves far less).
TEXTURE_PX_PER_M = 2500

OVERVIEW = {"pos": (1.35, -0.95, 0.85), "target": (0.45, 0.0, 0.05), "fovy": 45.0}


def _f(v) -> str:  # noqa: ANN001
    return " ".join(f"{float(x):.6g}" for x in v)


def _rgba(rgb, a: float = 1.0) -> str:  # noqa: ANN001
    return _f((*rgb, a))


def _lookat_xyaxes(pos, target) -> str:  # noqa: ANN001
    f = np.asarray(target, float) - np.asarray(pos, float)
    f /= np.linalg.norm(f)
    x = np.cross(f, [0, 0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(x, f)
    return _f((*x, *y))


def build_assets(spec: SceneSpec) -> dict[str, bytes]:
    """The files ``build_mjcf``'s model names (PNG textures of displayed and printed text), for
    ``mujoco.MjModel.from_xml_string(xml, assets)``: nothing is written to disk."""
    out: dict[str, bytes] = {}
    for o in spec.objects:
        if o.text is None:
            continue
        w_m, h_m = _text_area(o)
        bg = (1.0, 1.0, 1.0) if o.kind == "screen" else o.rgb
        img = text_image(o.text, int(w_m * TEXTURE_PX_PER_M), int(h_m * TEXTURE_PX_PER_M), bg)
        ok, png = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
        assert ok
        out[_texture_file(o)] = png.tobytes()
    return out


def _texture_file(o: SceneObject) -> str:
    return f"{o.id}_text.png"


def _text_area(o: SceneObject) -> tuple[float, float]:
    """(width along the image's left-right = -y, height along image-up = +x) of the text area, m."""
    ex, ey, _ = o.extents
    m = SCREEN_BEZEL_M if o.kind == "screen" else PRINT_MARGIN_M
    return ey - 2 * m, ex - 2 * m


def text_image(text: str, width_px: int, height_px: int, bg_rgb: tuple[float, float, float]) -> np.ndarray:
    """``text`` in dark letters on ``bg_rgb``, word-wrapped and as large as fits (RGB uint8)."""
    bg = tuple(int(round(255 * c)) for c in bg_rgb)
    fg = (0, 0, 0) if sum(bg) > 3 * 110 else (255, 255, 255)
    img = np.empty((height_px, width_px, 3), np.uint8)
    img[:] = bg
    font = cv2.FONT_HERSHEY_SIMPLEX
    words = text.split()
    margin = int(0.06 * min(width_px, height_px))
    for scale in np.arange(4.0, 0.3, -0.1):
        thick = max(1, int(round(scale * 2)))
        lines: list[str] = []
        for w in words:  # greedy word wrap at this scale
            trial = f"{lines[-1]} {w}" if lines else w
            if lines and cv2.getTextSize(trial, font, scale, thick)[0][0] <= width_px - 2 * margin:
                lines[-1] = trial
            else:
                lines.append(w)
        (_, th), base = cv2.getTextSize("Ag", font, scale, thick)
        line_h = int((th + base) * 1.5)
        widest = max(cv2.getTextSize(ln, font, scale, thick)[0][0] for ln in lines)
        if widest <= width_px - 2 * margin and line_h * len(lines) <= height_px - 2 * margin:
            break
    y = (height_px - line_h * len(lines)) // 2 + th + (line_h - th - base) // 2
    for ln in lines:
        tw = cv2.getTextSize(ln, font, scale, thick)[0][0]
        cv2.putText(img, ln, ((width_px - tw) // 2, y), font, scale, fg, thick, cv2.LINE_AA)
        y += line_h
    return img


def _panel_mesh(name: str, w_m: float, h_m: float, z0: float, z1: float) -> str:
    """A thin slab (x: ``h_m``, y: ``w_m``, z0..z1) whose top carries the texture upright in the image:
    the texture's left edge at +y, its top row at +x."""
    hx, hy = h_m / 2, w_m / 2
    v, tc = [], []
    for z in (z0, z1):
        for x, y in ((hx, hy), (hx, -hy), (-hx, -hy), (-hx, hy)):
            v.append((x, y, z))
            tc.append(((hy - y) / w_m, (hx - x) / h_m))
    faces = [(4, 6, 5), (4, 7, 6), (0, 1, 2), (0, 2, 3), (0, 4, 5), (0, 5, 1), (1, 5, 6), (1, 6, 2), (2, 6, 7), (2, 7, 3),
             (3, 7, 4), (3, 4, 0)]
    return (f'<mesh name="{name}" vertex="{_f(np.ravel(v))}" texcoord="{_f(np.ravel(tc))}" '
            f'face="{" ".join(str(i) for f in faces for i in f)}"/>')


def build_mjcf(spec: SceneSpec, robot: RobotDescription = DEFAULT_ROBOT, timestep: float = 0.002) -> str:
    parts = robot.mjcf()
    bodies = []
    excludes = [parts.contact]
    assets = []
    for o in spec.objects:
        if o.text is not None:
            w_m, h_m = _text_area(o)
            top = o.extents[2]
            assets.append(_panel_mesh(f"{o.id}/panel", w_m, h_m, top, top + 0.0005))
            assets.append(f'<texture name="{o.id}/text" type="2d" file="{_texture_file(o)}"/>')
            emission = SCREEN_EMISSION if o.kind == "screen" else 0.0
            assets.append(f'<material name="{o.id}/text" texture="{o.id}/text" emission="{emission}" specular="0" '
                          f'shininess="0"/>')
        if o.kind == "bowl":
            assets.append(_bowl_base_mesh(f"{o.id}/base", o.extents[0] / 2 - WALL_M * 0.5))
        if o.kind == "mesh":
            assert o.shape is not None
            v, f = visual_mesh(o.shape, o.extents)
            assets.append(f'<mesh name="{o.id}/mesh" vertex="{_f(v.ravel())}" face="{" ".join(str(int(i)) for i in f.ravel())}"/>')
        xml, exc = _object_xml(o, spec)
        bodies.append(xml)
        excludes.extend(exc)
    tx, ty = (TABLE_X[1] - TABLE_X[0]) / 2, (TABLE_Y[1] - TABLE_Y[0]) / 2
    cx, cy = (TABLE_X[1] + TABLE_X[0]) / 2, (TABLE_Y[1] + TABLE_Y[0]) / 2
    ov = OVERVIEW
    return f"""<mujoco model="semkin_{spec.name}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{timestep}" integrator="implicitfast" cone="elliptic" impratio="10"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
    <map znear="0.01" zfar="50"/>
  </visual>
  <default>
    <geom solref="0.004 1" solimp="0.95 0.99 0.001" friction="0.9 0.01 0.0005"/>
    {parts.default}
  </default>
  <asset>{"".join(assets)}</asset>
  <worldbody>
    <light name="key" type="directional" pos="0.5 0.5 3" dir="-0.2 -0.2 -1" diffuse="0.5 0.5 0.5" castshadow="false"/>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="4 4 0.1" rgba="0.18 0.18 0.2 1" contype="0" conaffinity="0"/>
    <geom name="table" type="box" pos="{cx:.4f} {cy:.4f} -0.02" size="{tx:.4f} {ty:.4f} 0.02" rgba="{_rgba(TABLE_RGB)}"/>
    <camera name="overview" pos="{_f(ov['pos'])}" xyaxes="{_lookat_xyaxes(ov['pos'], ov['target'])}" fovy="{ov['fovy']}"/>
    {parts.worldbody}
    {"".join(bodies)}
  </worldbody>
  <actuator>{parts.actuator}</actuator>
  <contact>
    <exclude body1="world" body2="shoulder_link"/>
    {"".join(excludes)}
  </contact>
</mujoco>"""


#: Sides of a bowl's base prism.
BOWL_BASE_SIDES = 32


def _bowl_base_mesh(name: str, radius_m: float) -> str:
    """A bowl's base: a convex prism of ``BOWL_BASE_SIDES`` sides, ``WALL_M`` thick, centred on its
    origin. Not a cylinder: MuJoCo's cylinder-cylinder contact let a rod lying on a cylinder base sink
    through it and the pair blow apart (a rod dropped into a bowl sent both flying); a convex mesh
    gives the rod a proper face to rest on."""
    h = WALL_M / 2
    v = [(radius_m * math.cos(2 * math.pi * k / BOWL_BASE_SIDES), radius_m * math.sin(2 * math.pi * k / BOWL_BASE_SIDES), z)
         for z in (-h, h) for k in range(BOWL_BASE_SIDES)]
    return f'<mesh name="{name}" vertex="{_f(np.ravel(v))}"/>'


def _object_xml(o: SceneObject, spec: SceneSpec) -> tuple[str, list[str]]:
    x, y, z, yaw = o.pose
    quat = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
    ex, ey, ez = o.extents
    rgba = _rgba(o.rgb)
    name = o.id
    head = f'<body name="{name}" pos="{_f((x, y, z))}" quat="{_f(quat)}">'
    free = f'<freejoint name="{name}/free"/>'
    g: list[str] = []
    excludes: list[str] = []
    dens = DENSITY.get(o.kind, 600.0)

    def geom(part: str, typ: str, pos, size, color: str = rgba, extra: str = "") -> None:  # noqa: ANN001
        g.append(f'<geom name="{name}/{part}" type="{typ}" pos="{_f(pos)}" size="{_f(size)}" rgba="{color}" density="{dens}" {extra}/>')

    if o.kind == "box" or o.kind == "plate":
        geom("body", "box", (0, 0, ez / 2), (ex / 2, ey / 2, ez / 2))
    elif o.kind == "screen":
        geom("body", "box", (0, 0, ez / 2), (ex / 2, ey / 2, ez / 2), color=_rgba(SCREEN_BEZEL_RGB))
    elif o.kind in ("cylinder", "peg"):
        geom("body", "cylinder", (0, 0, ez / 2), (ex / 2, ez / 2))
    elif o.kind == "sphere":
        geom("body", "sphere", (0, 0, ez / 2), (ex / 2,), extra=ROLLING_CONTACT)
    elif o.kind == "rod":
        # Drawn as a cylinder, colliding as a capsule of the same length: MuJoCo's convex collision of a
        # lying cylinder on a box (the table, a tray) or a cylinder is a degenerate line contact that
        # sometimes reports a deep penetration and launches the rod off the table; capsule-box and
        # capsule-plane contacts are analytic and stable. The rounded ends change nothing a rod is used for.
        r, half = ey / 2, ex / 2
        g.append(
            f'<geom name="{name}/body" type="cylinder" pos="0 0 {r:.5f}" size="{r:.5f} {half:.5f}" '
            f'quat="0.7071068 0 0.7071068 0" rgba="{rgba}" contype="0" conaffinity="0" density="0"/>'
        )
        vol_ratio = (math.pi * r * r * 2 * half) / (math.pi * r * r * 2 * max(half - r, 0.0) + 4 / 3 * math.pi * r ** 3)
        g.append(
            f'<geom name="{name}/collision" type="capsule" pos="0 0 {r:.5f}" size="{r:.5f} {max(half - r, 1e-4):.5f}" '
            f'quat="0.7071068 0 0.7071068 0" rgba="{_rgba(o.rgb, 0.0)}" density="{dens * vol_ratio:.1f}" group="3" {ROLLING_CONTACT}/>'
        )
    elif o.kind == "tray":
        geom("base", "box", (0, 0, WALL_M / 2), (ex / 2, ey / 2, WALL_M / 2))
        h = (ez - WALL_M) / 2
        for part, pos, size in (
            ("wall_px", (ex / 2 - WALL_M / 2, 0, WALL_M + h), (WALL_M / 2, ey / 2, h)),
            ("wall_nx", (-ex / 2 + WALL_M / 2, 0, WALL_M + h), (WALL_M / 2, ey / 2, h)),
            ("wall_py", (0, ey / 2 - WALL_M / 2, WALL_M + h), (ex / 2 - WALL_M, WALL_M / 2, h)),
            ("wall_ny", (0, -ey / 2 + WALL_M / 2, WALL_M + h), (ex / 2 - WALL_M, WALL_M / 2, h)),
        ):
            geom(part, "box", pos, size)
    elif o.kind == "bowl":
        r = ex / 2
        g.append(f'<geom name="{name}/base" type="mesh" mesh="{name}/base" pos="0 0 {WALL_M / 2:.5f}" rgba="{rgba}" '
                 f'density="{dens}"/>')
        n = 16
        h = (ez - WALL_M) / 2
        seg = 2 * r * math.tan(math.pi / n) * 1.02
        for k in range(n):
            a = 2 * math.pi * k / n
            rc = r - WALL_M / 2
            g.append(
                f'<geom name="{name}/wall{k}" type="box" pos="{_f((rc * math.cos(a), rc * math.sin(a), WALL_M + h))}" '
                f'quat="{_f((math.cos(a / 2), 0, 0, math.sin(a / 2)))}" size="{_f((WALL_M / 2, seg / 2, h))}" '
                f'rgba="{rgba}" density="{dens}"/>'
            )
    elif o.kind == "mesh":
        assert o.shape is not None
        g.append(f'<geom name="{name}/visual" type="mesh" mesh="{name}/mesh" rgba="{rgba}" contype="0" conaffinity="0" '
                 f'density="0" group="0"/>')
        for k, p in enumerate(collision_parts(o.shape, o.extents)):
            g.append(f'<geom name="{name}/part{k}" type="{p.type}" pos="{_f(p.pos)}" size="{_f(p.size)}" quat="{_f(p.quat)}" '
                     f'rgba="{_rgba(o.rgb, 0.0)}" density="{dens}" group="3"/>')
    elif o.kind == "button":
        base_rgba = _rgba((0.22, 0.22, 0.24))
        geom("base", "box", (0, 0, ez / 2), (ex / 2, ey / 2, ez / 2), color=base_rgba)
        cap_r = 0.3 * min(ex, ey)
        # The cap rests against the top of its travel, pushed up by a preloaded spring.
        g.append(
            f'<body name="{name}/cap" pos="0 0 {ez:.5f}">'
            f'<joint name="{name}/press" type="slide" axis="0 0 1" range="-{BUTTON_STROKE_M} 0" '
            f'stiffness="{BUTTON_SPRING_NPM}" springref="0.006" damping="3" armature="0.01"/>'
            f'<geom name="{name}/cap" type="cylinder" pos="0 0 {BUTTON_CAP_H_M / 2 - BUTTON_STROKE_M / 2:.5f}" '
            f'size="{cap_r:.5f} {BUTTON_CAP_H_M / 2 + BUTTON_STROKE_M / 2:.5f}" rgba="{rgba}" mass="0.02"/>'
            "</body>"
        )
        excludes.append(f'<exclude body1="{name}" body2="{name}/cap"/>')
    elif o.kind == "pegboard":
        _board_geoms(o, g, rgba)
        # Seated pegs are separate free bodies next to the board, standing on its base plate.
        holes = hole_world_xy(o)
        pd, _, ph = o.peg.size
        peg_rgba = _rgba(resolve_color(o.peg.color))
        pegs = []
        for idx in spec.filled_holes(o):
            wx, wy = holes[idx]
            pid = seated_peg_id(o.id, idx)
            pegs.append(
                f'<body name="{pid}" pos="{_f((wx, wy, z + BOARD_BASE_M))}"><freejoint name="{pid}/free"/>'
                f'<geom name="{pid}/body" type="cylinder" pos="0 0 {ph / 2:.5f}" size="{pd / 2:.5f} {ph / 2:.5f}" '
                f'rgba="{peg_rgba}" density="{DENSITY["peg"]}"/></body>'
            )
        return head + "".join(g) + "</body>" + "".join(pegs), excludes
    if o.text is not None:  # the display, or the print on the top: seen, never touched
        g.append(f'<geom name="{name}/panel" type="mesh" mesh="{name}/panel" material="{name}/text" contype="0" '
                 f'conaffinity="0" density="0" group="0"/>')
    body = head + ("" if o.is_fixture else free) + "".join(g) + "</body>"
    return body, excludes


def _board_geoms(o: SceneObject, g: list[str], rgba: str) -> None:
    """A board with real square holes: the top layer is the board area minus the holes, cut into
    as few boxes as the hole edges allow; a dark base plate closes the holes at the bottom."""
    ex, ey, ez = o.extents
    h = o.hole_size
    holes = [(px, py) for _, px, py in hole_centres(o)]
    xs = sorted({-ex / 2, ex / 2, *[px - h / 2 for px, _ in holes], *[px + h / 2 for px, _ in holes]})
    ys = sorted({-ey / 2, ey / 2, *[py - h / 2 for _, py in holes], *[py + h / 2 for _, py in holes]})
    xs = _dedupe(xs)
    ys = _dedupe(ys)
    solid = np.ones((len(xs) - 1, len(ys) - 1), dtype=bool)
    for i in range(len(xs) - 1):
        for j in range(len(ys) - 1):
            cx, cy = (xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2
            if any(abs(cx - px) < h / 2 and abs(cy - py) < h / 2 for px, py in holes):
                solid[i, j] = False
    # Greedy rectangle merge: runs along y, then extend along x while the run is identical.
    used = np.zeros_like(solid)
    top_h = ez - BOARD_BASE_M
    zc = BOARD_BASE_M + top_h / 2
    k = 0
    for i in range(solid.shape[0]):
        j = 0
        while j < solid.shape[1]:
            if not solid[i, j] or used[i, j]:
                j += 1
                continue
            j1 = j
            while j1 + 1 < solid.shape[1] and solid[i, j1 + 1] and not used[i, j1 + 1]:
                j1 += 1
            i1 = i
            while i1 + 1 < solid.shape[0] and solid[i1 + 1, j:j1 + 1].all() and not used[i1 + 1, j:j1 + 1].any():
                i1 += 1
            used[i:i1 + 1, j:j1 + 1] = True
            x0, x1, y0, y1 = xs[i], xs[i1 + 1], ys[j], ys[j1 + 1]
            g.append(
                f'<geom name="{o.id}/top{k}" type="box" pos="{_f(((x0 + x1) / 2, (y0 + y1) / 2, zc))}" '
                f'size="{_f(((x1 - x0) / 2, (y1 - y0) / 2, top_h / 2))}" rgba="{rgba}"/>'
            )
            k += 1
            j = j1 + 1
    g.append(
        f'<geom name="{o.id}/base" type="box" pos="0 0 {BOARD_BASE_M / 2}" size="{_f((ex / 2, ey / 2, BOARD_BASE_M / 2))}" '
        f'rgba="{_rgba(HOLE_RGB)}"/>'
    )


def _dedupe(v: list[float]) -> list[float]:
    out = [v[0]]
    for a in v[1:]:
        if a - out[-1] > 1e-6:
            out.append(a)
    return out


def hole_world_xy(o: SceneObject) -> dict[tuple[int, ...], tuple[float, float]]:
    x, y, _, yaw = o.pose
    c, s = math.cos(yaw), math.sin(yaw)
    return {i: (x + c * px - s * py, y + s * px + c * py) for i, px, py in hole_centres(o)}


__all__ = ["build_assets", "build_mjcf", "hole_world_xy", "GridLayout"]


def image_hole_indices(o: SceneObject, yaw: float | None = None) -> dict[tuple[int, ...], tuple[int, ...]]:
    """The board's own hole index -> its index in the image frame, as perception numbers holes
    (DESIGN.md, "Scene files"): a grid is indexed in the board axis nearest world +x (image-up;
    row 0 at largest x along it, column 0 at largest y), a circle from the hole nearest image-up,
    clockwise seen from above. ``yaw``: the board's yaw (default: its pose's)."""
    yaw = o.pose[3] if yaw is None else yaw
    lay = o.layout
    if isinstance(lay, GridLayout):
        k = int(round(yaw / (np.pi / 2)))
        eff = k * np.pi / 2  # own axes turned by k quarter turns give the axis nearest +x
        rows, cols = (lay.rows, lay.cols) if k % 2 == 0 else (lay.cols, lay.rows)
        out: dict[tuple[int, ...], tuple[int, ...]] = {}
        c, s = np.cos(eff), np.sin(eff)
        for r in range(lay.rows):
            for col in range(lay.cols):
                px, py = ((lay.rows - 1) / 2 - r) * lay.pitch, ((lay.cols - 1) / 2 - col) * lay.pitch
                # The image-aligned board frame is the own frame turned by -eff: there the hole lies at R(eff)(px, py).
                u, v = c * px - s * py, s * px + c * py
                out[(r, col)] = (int(round((rows - 1) / 2 - u / lay.pitch)), int(round((cols - 1) / 2 - v / lay.pitch)))
        return out
    assert isinstance(lay, CircleLayout)
    n = lay.holes
    ang = [(yaw - 2 * np.pi * i / n + np.pi) % (2 * np.pi) - np.pi for i in range(n)]
    i0 = int(np.argmin(np.abs(ang)))
    return {(i,): ((i - i0) % n,) for i in range(n)}
