"""Report maths, scene generation and figures of the paper's experiments (issue 7; design notes section 6).

Pure Python (numpy, yaml; matplotlib only inside the plotting functions, with the Agg backend): nothing here talks to
ROS, so all of it is unit-tested without a master (test/test_experiments.py). The ROS side is
scripts/run_experiments, which starts the simulated stack, runs the trials and hands their records to these functions.

Conventions: positions in the simulator's world frame (= base_footprint: x away from the robot, y to its left, z up),
metres and radians; a "trial" is a dict as written to results.json.
"""

import copy
import datetime
import math
import os
import platform
import random
import re

import yaml

# The simulator's table and the point the fixed pregrasps look at (pick_executive.yaml: workspace_centre).
TABLE_HEIGHT = 0.75
TABLE_CENTRE = (0.6, 0.0)
TABLE_SIZE = (1.2, 0.8)
WORKSPACE_CENTRE = (0.6, 0.0)
# Widest opening of the PR2 gripper (pr2_gripper.urdf: fingertip gap 0-0.09 m).
MAX_GRIPPER_OPENING = 0.09

# The 8 directions of the basin's success radius: angle in degrees from world +x (away from the robot),
# counter-clockwise (towards +y, the robot's left), and a name that says where that is from the robot.
DIRECTIONS = [
    (0, "+x (away)"),
    (45, "+x+y"),
    (90, "+y (left)"),
    (135, "-x+y"),
    (180, "-x (towards robot)"),
    (225, "-x-y"),
    (270, "-y (right)"),
    (315, "+x-y"),
]

# Codes the runner adds to the Pickup/ClearTable result codes for what happened around an action.
RUNNER_CODES = {
    "TIMEOUT": "the action did not finish within the wall-clock limit and was cancelled",
    "SCENE_INVALID": "load_scene refused the generated scene (e.g. two objects interpenetrate)",
    "NO_RESULT": "the server ended the goal without a result (rejected, lost)",
    "STACK_DIED": "the simulated stack stopped answering during the trial",
    "NOT_LIFTED": "the executive reported success but the ground truth shows the target was not lifted",
    "WRONG_OBJECT": "an object other than the target was lifted",
}


# ----------------------------------------------------------------------------------------------------------------------
# Basin of attraction (experiment 1)
# ----------------------------------------------------------------------------------------------------------------------


def _frange_count(extent, step):
    """Number of whole steps that fit in extent (tolerant to 0.2 / 0.02 giving 9.999...)."""
    return int(math.floor(extent / step + 1e-9))


def basin_offsets(step, extent, rays_only=False):
    """Can offsets (dx, dy) from the pregrasp's centre to try, centre first.

    rays_only: the centre and points every `step` out to `extent` along the 8 compass/diagonal directions (a short
    run that still gives every direction's radius). Otherwise the square grid of spacing `step` clipped to the disc
    of radius `extent`: the diagonal rays then hold the grid's diagonal points, sqrt(2) * step apart.
    Offsets are rounded to a micrometre (no 0.30000000000000004 in file names and JSON).
    """
    if step <= 0 or extent < 0:
        raise ValueError("step must be positive and extent non-negative")
    offsets = [(0.0, 0.0)]
    if rays_only:
        for k in range(1, _frange_count(extent, step) + 1):
            for angle, _ in DIRECTIONS:
                a = math.radians(angle)
                offsets.append((round(k * step * math.cos(a), 6), round(k * step * math.sin(a), 6)))
        return offsets
    n = _frange_count(extent, step)
    grid = []
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            if (i, j) == (0, 0):
                continue
            if math.hypot(i, j) * step <= extent + 1e-9:
                grid.append((round(i * step, 6), round(j * step, 6)))
    # Nearest first: a run cut short still has the inner rings, which is where the radius is decided.
    grid.sort(key=lambda o: (math.hypot(*o), math.atan2(o[1], o[0])))
    return offsets + grid


def ray_radii(trials, tolerance=1e-4):
    """Success radius along each of the 8 DIRECTIONS from trials [{'offset': [dx, dy], 'success': bool}, ...].

    The radius of a direction is the largest distance along its ray such that every tried position on the ray up to
    it (the centre included) succeeded. Positions count as on the ray when they lie within `tolerance` of it.
    Anything not a success (failure, timeout, invalid scene) breaks the ray: a position not proven counts against.
    Returns {angle: {'name', 'radius', 'complete', 'first_failure', 'points'}}: complete is True when no position on
    the ray failed (so the radius is only a lower bound, the run's extent); first_failure is the distance of the
    first failed position (None if none); points counts the tried positions on the ray, centre included.
    """
    out = {}
    centre = [t for t in trials if math.hypot(*t["offset"]) < tolerance]
    for angle, name in DIRECTIONS:
        a = math.radians(angle)
        ux, uy = math.cos(a), math.sin(a)
        on_ray = [(0.0, bool(t["success"])) for t in centre]
        for t in trials:
            dx, dy = t["offset"]
            along = dx * ux + dy * uy
            across = abs(-dx * uy + dy * ux)
            if along > tolerance and across <= tolerance:
                on_ray.append((along, bool(t["success"])))
        on_ray.sort(key=lambda p: p[0])
        radius, first_failure = 0.0, None
        for distance, ok in on_ray:
            if not ok:
                first_failure = distance
                break
            radius = distance
        if first_failure is not None and first_failure <= tolerance:
            radius = 0.0  # the centre itself failed: no direction has a basin
        out[angle] = {
            "name": name,
            "radius": round(radius, 6),
            "complete": first_failure is None and bool(on_ray),
            "first_failure": None if first_failure is None else round(first_failure, 6),
            "points": len(on_ray),
        }
    return out


def radius_polygon(radii, centre=WORKSPACE_CENTRE):
    """World xy vertices (closed) of the polygon through each direction's success radius: the paper's red polygon."""
    points = []
    for angle, _ in DIRECTIONS:
        r = radii[angle]["radius"]
        points.append((centre[0] + r * math.cos(math.radians(angle)), centre[1] + r * math.sin(math.radians(angle))))
    return points + points[:1]


# ----------------------------------------------------------------------------------------------------------------------
# Scene files
# ----------------------------------------------------------------------------------------------------------------------


def load_scene_file(path):
    """A scene file as a dict (yaml.safe_load)."""
    with open(path) as f:
        return yaml.safe_load(f)


def dump_scene(scene, header=""):
    """Scene file text: optional comment header, then the scene in block style with flow-style leaves.

    Floats are rounded to 1e-6 (a micrometre, a microradian), far below anything the simulator resolves, so the files
    stay readable and a round trip through yaml.safe_load gives the same numbers.
    """

    def clean(value):
        if isinstance(value, float):
            return round(value, 6) + 0.0  # + 0.0: no "-0.0" in the files
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v) for v in value]
        return value

    text = yaml.safe_dump(clean(scene), default_flow_style=None, sort_keys=False, width=120)
    lines = ["# " + line if line else "#" for line in header.splitlines()]
    return ("\n".join(lines) + "\n" if lines else "") + text


def write_scene(path, scene, header=""):
    """Writes dump_scene(scene, header) to path (directories created) and returns the absolute path."""
    path = os.path.abspath(path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(dump_scene(scene, header))
    return path


def find_object(scene, name):
    """The object dict of that name in a scene dict (KeyError if absent)."""
    for obj in scene.get("objects") or []:
        if obj["name"] == name:
            return obj
    raise KeyError("no object '%s' in the scene" % name)


def with_pose(scene, name, xyz=None, rpy=None):
    """A deep copy of scene with object `name` moved to xyz (and rotated to rpy, if given)."""
    out = copy.deepcopy(scene)
    obj = find_object(out, name)
    pose = obj.setdefault("pose", {})
    if xyz is not None:
        pose["xyz"] = [float(v) for v in xyz]
    if rpy is not None:
        pose["rpy"] = [float(v) for v in rpy]
    return out


def basin_scene(template, offset, name="soup_can", centre=WORKSPACE_CENTRE):
    """The soup-can template with the can at centre + offset, at its template height."""
    z = find_object(template, name)["pose"]["xyz"][2]
    return with_pose(template, name, xyz=(centre[0] + offset[0], centre[1] + offset[1], z))


def offset_tag(offset):
    """File-name tag of an offset in mm, e.g. (0.04, -0.02) -> 'x+040_y-020'."""
    return "x%+04d_y%+04d" % (round(offset[0] * 1000), round(offset[1] * 1000))


# ----------------------------------------------------------------------------------------------------------------------
# Tea box trials (experiment 2)
# ----------------------------------------------------------------------------------------------------------------------


def teabox_trials(seed, n, obstacle_fraction=0.3, top_radius=0.05, side_yaw_range=math.radians(30.0)):
    """The seeded trial list of experiment 2: n top trials, then n side trials.

    Top: lying tea box, yaw uniform in [0, 2 pi), centroid uniform over the disc of radius top_radius (paper:
    "within +-5 cm of the gripper's centerline") around the workspace centre. Side: upright, narrow side towards the
    gripper, yaw uniform in +-side_yaw_range about the template's facing; round(obstacle_fraction * n) of them (the
    paper: 3 of 10) with the soup can obstacle, which ones drawn by the seed too.
    Each set has its own random stream (seeded from the seed and the set's name), so the first k trials of a larger
    run are the same as a k-trial run with the same seed; only the obstacle assignment depends on n.
    Returns [{'set', 'index', 'dx', 'dy', 'yaw', 'obstacle'}]; dx, dy relative to the template's position for side
    trials (always 0: the paper varies only the orientation there), to the workspace centre for top trials.
    """
    top_rng = random.Random("%s-teabox-top" % seed)
    side_rng = random.Random("%s-teabox-side" % seed)
    obstacle_rng = random.Random("%s-teabox-obstacle-%d" % (seed, n))
    trials = []
    for i in range(n):
        yaw = top_rng.uniform(0.0, 2.0 * math.pi)
        r = top_radius * math.sqrt(top_rng.random())  # sqrt: uniform over the disc's area, not its radius
        phi = top_rng.uniform(0.0, 2.0 * math.pi)
        trials.append({"set": "top", "index": i, "dx": r * math.cos(phi), "dy": r * math.sin(phi), "yaw": yaw,
                       "obstacle": False})
    with_obstacle = set(obstacle_rng.sample(range(n), int(round(obstacle_fraction * n)))) if n else set()
    for i in range(n):
        yaw = side_rng.uniform(-side_yaw_range, side_yaw_range)
        trials.append({"set": "side", "index": i, "dx": 0.0, "dy": 0.0, "yaw": yaw, "obstacle": i in with_obstacle})
    return trials


def teabox_scene(trial, top_template, side_template, obstacle_template, name="tea_box", centre=WORKSPACE_CENTRE):
    """Scene dict of one teabox_trials() entry.

    Top: the lying box of top_template (its roll kept) at centre + (dx, dy) with the trial's yaw about world z.
    Side: side_template's upright box, or obstacle_template (box and soup can) for obstacle trials, turned to the
    trial's yaw about world z. The side templates' own yaw is replaced: their narrow side faces the robot at yaw 0.
    """
    if trial["set"] == "top":
        box = find_object(top_template, name)
        roll, pitch = (box["pose"].get("rpy") or [0.0, 0.0, 0.0])[:2]
        z = box["pose"]["xyz"][2]
        return with_pose(top_template, name, xyz=(centre[0] + trial["dx"], centre[1] + trial["dy"], z),
                         rpy=(roll, pitch, trial["yaw"]))
    template = obstacle_template if trial["obstacle"] else side_template
    x, y, z = find_object(template, name)["pose"]["xyz"]
    return with_pose(template, name, xyz=(x + trial["dx"], y + trial["dy"], z), rpy=(0.0, 0.0, trial["yaw"]))


# ----------------------------------------------------------------------------------------------------------------------
# Object geometry (checks of hand-made and generated scenes)
# ----------------------------------------------------------------------------------------------------------------------


def rpy_matrix(rpy):
    """Rotation matrix (list of rows) of fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


# The mug of scenes/objects/mug.urdf (one link): a cylinder body and a box handle at +x. Used for footprints and
# heights only; the simulator reads the URDF itself.
MUG_PARTS = [
    {"shape": "cylinder", "size": {"diameter": 0.08, "height": 0.095}, "origin": (0.0, 0.0, 0.0)},
    {"shape": "box", "size": [0.024, 0.012, 0.06], "origin": (0.052, 0.0, 0.0)},
]


def _parts(obj):
    """Primitive parts [(shape, size, origin)] of a scene object (URDF: the mug only)."""
    if obj["shape"] == "urdf":
        if os.path.basename(obj.get("file", "")) != "mug.urdf":
            raise ValueError("%s: only objects/mug.urdf is known to the geometry checks" % obj["name"])
        return [(p["shape"], p["size"], p["origin"]) for p in MUG_PARTS]
    if obj["shape"] not in ("box", "cylinder", "sphere"):
        raise ValueError("%s: shape '%s' has no geometry here" % (obj["name"], obj["shape"]))
    return [(obj["shape"], obj["size"], (0.0, 0.0, 0.0))]


def _part_extents(shape, size):
    """Local half extents (x, y, z) of a primitive's bounding box."""
    if shape == "box":
        return [0.5 * s for s in size]
    if shape == "cylinder":
        return [0.5 * size["diameter"], 0.5 * size["diameter"], 0.5 * size["height"]]
    return [0.5 * size["diameter"]] * 3


def object_vertical_extent(obj):
    """(bottom z, top z) of an object at its pose (boxes exact; cylinders and spheres exact for any tilt)."""
    pose = obj["pose"]
    x, y, z = pose["xyz"]
    R = rpy_matrix(pose.get("rpy") or [0.0, 0.0, 0.0])
    lo, hi = float("inf"), -float("inf")
    for shape, size, origin in _parts(obj):
        cz = z + sum(R[2][k] * origin[k] for k in range(3))
        if shape == "box":
            half = sum(abs(R[2][k]) * 0.5 * size[k] for k in range(3))
        elif shape == "cylinder":
            c = abs(R[2][2])  # cosine of the axis' tilt from vertical
            half = 0.5 * size["height"] * c + 0.5 * size["diameter"] * math.sqrt(max(0.0, 1.0 - c * c))
        else:
            half = 0.5 * size["diameter"]
        lo, hi = min(lo, cz - half), max(hi, cz + half)
    return lo, hi


def object_footprint(obj, circle_sides=32):
    """Convex polygons (lists of world xy) covering the object's projection on the table, one per part.

    Boxes: the hull of their projected corners (exact). Upright cylinders and spheres: a polygon circumscribing the
    circle (so an overlap test on it errs towards "overlap"). Tilted cylinders: their bounding box's projection.
    """
    pose = obj["pose"]
    x, y, z = pose["xyz"]
    R = rpy_matrix(pose.get("rpy") or [0.0, 0.0, 0.0])
    polygons = []
    for shape, size, origin in _parts(obj):
        cx = x + sum(R[0][k] * origin[k] for k in range(3))
        cy = y + sum(R[1][k] * origin[k] for k in range(3))
        round_upright = shape == "sphere" or (shape == "cylinder" and abs(R[2][2]) > 0.999)
        if round_upright:
            radius = 0.5 * size["diameter"] / math.cos(math.pi / circle_sides)
            polygons.append([(cx + radius * math.cos(2 * math.pi * (i + 0.5) / circle_sides),
                              cy + radius * math.sin(2 * math.pi * (i + 0.5) / circle_sides))
                             for i in range(circle_sides)])
            continue
        h = _part_extents(shape, size)
        corners = []
        for sx in (-1, 1):
            for sy in (-1, 1):
                for sz in (-1, 1):
                    local = (sx * h[0], sy * h[1], sz * h[2])
                    corners.append((cx + sum(R[0][k] * local[k] for k in range(3)),
                                    cy + sum(R[1][k] * local[k] for k in range(3))))
        polygons.append(convex_hull(corners))
    return polygons


def convex_hull(points):
    """Convex hull (counter-clockwise, no repeated first point) of 2D points: Andrew's monotone chain."""
    pts = sorted(set((round(px, 12), round(py, 12)) for px, py in points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def edge_normals(poly):
    """Unit normals of a convex polygon's edges (zero-length edges skipped): the separating-axis candidates."""
    for i in range(len(poly)):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % len(poly)]
        nx, ny = y1 - y0, x0 - x1
        norm = math.hypot(nx, ny)
        if norm > 0:
            yield nx / norm, ny / norm


def polygon_gap(a, b):
    """Separating gap between two convex polygons: > 0 the largest gap along any edge normal (separated by at least
    that much along that axis), <= 0 they overlap (by at least -gap along every edge normal)."""
    best = -float("inf")
    for poly in (a, b):
        for nx, ny in edge_normals(poly):
            pa = [px * nx + py * ny for px, py in a]
            pb = [px * nx + py * ny for px, py in b]
            best = max(best, max(min(pb) - max(pa), min(pa) - max(pb)))
    return best


def footprint_gap(obj_a, obj_b):
    """Smallest polygon_gap between the two objects' footprint parts (negative: the footprints overlap)."""
    return min(polygon_gap(pa, pb) for pa in object_footprint(obj_a) for pb in object_footprint(obj_b))


def grasp_width(obj):
    """Narrowest horizontal width of an object (m): what the fingers must close across from the top or the side.

    Boxes: the smallest extent of the footprint polygon over its edge normals; round things: the diameter (for the
    mug: its body). An object is graspable by the PR2 gripper when this is below MAX_GRIPPER_OPENING with a margin.
    """
    parts = object_footprint(obj)
    poly = parts[0]  # the first part is the body (the mug's handle is not what is grasped)
    best = float("inf")
    for nx, ny in edge_normals(poly):
        proj = [px * nx + py * ny for px, py in poly]
        best = min(best, max(proj) - min(proj))
    return best


def check_scene(scene, table_height=TABLE_HEIGHT, centre=WORKSPACE_CENTRE, max_distance=0.12, min_gap=0.002,
                resting_tolerance=0.002, max_width=MAX_GRIPPER_OPENING - 0.005):
    """Problems of a hand-made clutter scene as a list of strings (empty: fine).

    Checks every object rests on the table (bottom within resting_tolerance of table_height), lies within
    max_distance of the workspace centre (the fixed pregrasps' camera must see it), is narrow enough to grasp
    (grasp_width <= max_width), and that no two footprints come closer than min_gap (all objects stand on the table,
    so footprints apart means not interpenetrating).
    """
    problems = []
    objects = scene.get("objects") or []
    names = [o["name"] for o in objects]
    if len(set(names)) != len(names):
        problems.append("object names are not unique")
    for o in objects:
        bottom, _ = object_vertical_extent(o)
        if abs(bottom - table_height) > resting_tolerance:
            problems.append("%s: bottom at z %.4f, not on the table (%.3f)" % (o["name"], bottom, table_height))
        x, y = o["pose"]["xyz"][:2]
        d = math.hypot(x - centre[0], y - centre[1])
        if d > max_distance:
            problems.append("%s: %.3f m from the workspace centre (max %.3f)" % (o["name"], d, max_distance))
        w = grasp_width(o)
        if w > max_width:
            problems.append("%s: %.3f m wide, too wide for the gripper (max %.3f)" % (o["name"], w, max_width))
    for i in range(len(objects)):
        for j in range(i + 1, len(objects)):
            gap = footprint_gap(objects[i], objects[j])
            if gap < min_gap:
                problems.append("%s and %s: footprints %.4f m apart (min %.4f)" %
                                (objects[i]["name"], objects[j]["name"], gap, min_gap))
    return problems


# ----------------------------------------------------------------------------------------------------------------------
# Result records, ground truth and clutter summaries
# ----------------------------------------------------------------------------------------------------------------------

# GetObjectPoses' location constants (pr2_sim_bullet/srv/GetObjectPoses.srv).
ON_TABLE, IN_BIN, ELSEWHERE = 0, 1, 2
LOCATION_NAMES = {ON_TABLE: "ON_TABLE", IN_BIN: "IN_BIN", ELSEWHERE: "ELSEWHERE"}


def code_names(constants):
    """{value: NAME} of a message class's or dict's upper-case int constants (e.g. PickupResult's error codes)."""
    items = constants.items() if isinstance(constants, dict) else ((k, getattr(constants, k)) for k in dir(constants))
    out = {}
    for name, value in items:
        if name.isupper() and isinstance(value, int) and not isinstance(value, bool):
            out.setdefault(value, name)
    return out


def on_table_fallback(position, table_height=TABLE_HEIGHT, centre=TABLE_CENTRE, size=TABLE_SIZE, max_height=0.3):
    """Whether a position counts as on the table when the simulator gives no location: its centre over the table
    top and less than max_height above it (the simulator's own kOnTableHeight rule, without the in-hand test)."""
    x, y, z = position
    return (abs(x - centre[0]) <= 0.5 * size[0] and abs(y - centre[1]) <= 0.5 * size[1]
            and table_height < z < table_height + max_height)


def truth_snapshot(names, positions, locations=None):
    """Ground truth as {name: {'xyz': [..], 'location': NAME}}; location from the simulator when given (one per
    object), else 'ON_TABLE' or 'OFF_TABLE' by on_table_fallback."""
    snap = {}
    for i, name in enumerate(names):
        xyz = [float(v) for v in positions[i]]
        if locations is not None and len(locations) == len(names):
            loc = LOCATION_NAMES.get(int(locations[i]), "UNKNOWN_%d" % int(locations[i]))
        else:
            loc = "ON_TABLE" if on_table_fallback(xyz) else "OFF_TABLE"
        snap[name] = {"xyz": xyz, "location": loc}
    return snap


def lifted(before, after, name, min_rise=0.05):
    """Whether object `name` was lifted between two truth snapshots: risen by more than min_rise and, if the
    simulator says where it is, no longer on the table nor in the bin (held: ELSEWHERE)."""
    if name not in before or name not in after:
        return False
    rise = after[name]["xyz"][2] - before[name]["xyz"][2]
    if rise <= min_rise:
        return False
    return after[name]["location"] in ("ELSEWHERE", "OFF_TABLE")


def objects_left_table(before, after):
    """Names on the table in `before` and not in `after` (sorted)."""
    return sorted(n for n, v in before.items()
                  if v["location"] == "ON_TABLE" and n in after and after[n]["location"] != "ON_TABLE")


def removed(snapshot, has_location):
    """Whether an object of a final snapshot counts as removed: in the bin when the simulator says where objects
    are, else simply no longer on the table."""
    return snapshot["location"] == "IN_BIN" if has_location else snapshot["location"] != "ON_TABLE"


def clutter_scene_summary(initial, final, attempts, stop_name="", has_location=True):
    """Per-scene numbers of a clear-table run.

    initial, final: truth snapshots after load_scene and at the end. attempts: the pickups of the run in order, as
    dicts with 'success' (bool), 'error_name' and 'phase_names'. The run's last pickup is its closing look when the
    run stopped CLEARED with NOTHING_SEEN or NO_VIABLE_GRASP: it is not counted as an attempt (it is how clearing
    ends) unless objects were still on the table, where it is the paper's first failure mode (out of view) and its
    reason is kept as a failure.
    Returns a dict: present (on the table after loading), removed, elsewhere (off the table, not in the bin: floor,
    hand), left (still on the table), attempts, grasp_attempts (pickups that reached the GRASP phase), grasps (GRASP
    phases: a pickup's regrasp after a miss adds one), successes,
    grasp_success_rate (successes / attempts; None without attempts), removal_rate, failures {reason: count}.
    """
    present = sorted(n for n, v in initial.items() if v["location"] == "ON_TABLE")
    n_removed = sum(1 for n in present if n in final and removed(final[n], has_location))
    left = sum(1 for n in present if n in final and final[n]["location"] == "ON_TABLE")
    counted = list(attempts)
    closing = None
    if (counted and stop_name == "CLEARED" and not counted[-1]["success"]
            and counted[-1]["error_name"] in ("NOTHING_SEEN", "NO_VIABLE_GRASP")):
        closing = counted.pop()
    failures = {}
    for a in counted:
        if not a["success"]:
            failures[a["error_name"]] = failures.get(a["error_name"], 0) + 1
    if closing is not None and left > 0:
        key = closing["error_name"] + " (objects left)"
        failures[key] = failures.get(key, 0) + 1
    successes = sum(1 for a in counted if a["success"])
    return {
        "present": len(present),
        "removed": n_removed,
        "elsewhere": len(present) - n_removed - left,
        "left": left,
        "attempts": len(counted),
        "grasp_attempts": sum(1 for a in counted if "GRASP" in (a.get("phase_names") or [])),
        "grasps": sum((a.get("phase_names") or []).count("GRASP") for a in counted),
        "successes": successes,
        "grasp_success_rate": successes / len(counted) if counted else None,
        "removal_rate": n_removed / len(present) if present else None,
        "failures": failures,
    }


def clutter_totals(summaries):
    """Totals over per-scene clutter_scene_summary() dicts (same keys; rates recomputed from the sums)."""
    keys = ("present", "removed", "elsewhere", "left", "attempts", "grasp_attempts", "grasps", "successes")
    total = {k: sum(s[k] for s in summaries) for k in keys}
    failures = {}
    for s in summaries:
        for reason, count in s["failures"].items():
            failures[reason] = failures.get(reason, 0) + count
    total["failures"] = dict(sorted(failures.items(), key=lambda kv: (-kv[1], kv[0])))
    total["grasp_success_rate"] = total["successes"] / total["attempts"] if total["attempts"] else None
    total["removal_rate"] = total["removed"] / total["present"] if total["present"] else None
    total["scenes"] = len(summaries)
    return total


def count_successes(trials, key="success"):
    """(successes, trials) over records, ignoring those marked invalid (their scene never ran)."""
    ran = [t for t in trials if t.get("error_name") != "SCENE_INVALID"]
    return sum(1 for t in ran if t.get(key)), len(ran)


def teabox_target_met(successes, trials):
    """The issue's tea box target for one set: all of the paper's 10 trials (10/10), at least 98 % of a larger
    randomised run."""
    if trials <= 0:
        return False
    return successes == trials if trials <= 10 else successes >= 0.98 * trials


# ----------------------------------------------------------------------------------------------------------------------
# Text: tables, numbers, progress, machine
# ----------------------------------------------------------------------------------------------------------------------


# ----------------------------------------------------------------------------------------------------------------------
# Frame-to-grasp latency (issue target: at most 50 ms from a new gripper frame to the local adjusted grasp)
# ----------------------------------------------------------------------------------------------------------------------

_NUM = r"(\?|-?[0-9]+(?:\.[0-9]+)?)"
# The log lines that measure it (pick_executive.cpp after each local grasp, adjust_grasp_server.cpp per goal), each
# with the names of its numbers in order. A '?' is a stage whose message did not arrive (no number for it).
LATENCY_LINES = [
    (re.compile(r"pick_executive: frame to local grasp %s ms \(wall\): %s frame to cloud \(the stereo chain: %s to "
                r"the rectified image, %s to the disparity, %s to the cloud\), %s cloud to grasp" % ((_NUM,) * 6)),
     ["frame to local grasp", "frame to cloud (stereo chain)", "frame to rectified image", "rectified to disparity",
      "disparity to cloud", "cloud to grasp"]),
    (re.compile(r"pick_executive: cloud to local grasp %s ms \(wall\): %s before the goal, %s preparing, %s "
                r"searching, %s to the result" % ((_NUM,) * 5)),
     ["cloud to local grasp", "before the goal", "preparing", "searching", "to the result"]),
    (re.compile(r"grasp_adjust: goal prepared in %s ms: %s for the cloud, %s tf, %s conversion, %s crop and normals"
                % ((_NUM,) * 5)),
     ["goal prepared (global and local goals)", "waiting for the cloud", "waiting for tf",
      "conversion (hand filter inside)", "crop and normals"]),
]


def latency_samples(lines):
    """Every latency figure of a stack log, as {measure name: [ms, ...]} in LATENCY_LINES order; lines that do not
    match are ignored (they are most of the log)."""
    samples = {}
    for _, names in LATENCY_LINES:
        for name in names:
            samples[name] = []
    for line in lines:
        for pattern, names in LATENCY_LINES:
            m = pattern.search(line)
            if not m:
                continue
            for name, value in zip(names, m.groups()):
                if value != "?":
                    samples[name].append(float(value))
            break
    return samples


def percentile(values, q):
    """The q-th percentile (0-100) of values by linear interpolation between the closest ranks (numpy's default)."""
    if not values:
        raise ValueError("no values")
    v = sorted(values)
    pos = (len(v) - 1) * q / 100.0
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def latency_stats(samples):
    """{name: {n, median, p90, min, max}} of the measures that have samples (ms, rounded to 0.1)."""
    stats = {}
    for name, values in samples.items():
        if values:
            stats[name] = {"n": len(values), "median": round(percentile(values, 50), 1),
                           "p90": round(percentile(values, 90), 1), "min": round(min(values), 1),
                           "max": round(max(values), 1)}
    return stats


def latency_table(stats, target_ms=50.0):
    """The markdown of latency_stats (a measure's parts marked \u21b3) with a verdict on the target; '' when nothing
    was measured."""
    if not stats:
        return ""
    first = {names[0] for _, names in LATENCY_LINES}
    rows = [[name if name in first else "\u21b3 " + name, s["n"], s["median"], s["p90"], s["min"], s["max"]]
            for name, s in stats.items()]
    text = markdown_table(["measure (wall ms)", "n", "median", "p90", "min", "max"], rows,
                          ["l", "r", "r", "r", "r", "r"])
    total = stats.get("frame to local grasp")
    if total:
        verdict = ("met by every local grasp" if total["max"] <= target_ms else
                   "met by at least 90 % of the local grasps" if total["p90"] <= target_ms else "not met")
        text += "\nTarget, at most %.0f ms from a new gripper frame to the local grasp: %s (median %.1f, p90 %.1f, " \
                "max %.1f ms over %d).\n" % (target_ms, verdict, total["median"], total["p90"], total["max"],
                                              total["n"])
    return text


def markdown_table(headers, rows, align=None):
    """A GitHub markdown table. align: one of 'l', 'r', 'c' per column (default: left). Cells are str()-ed, '|'
    escaped and newlines flattened so a message cannot break the table."""

    def cell(value):
        return str(value).replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ").strip()

    align = align or ["l"] * len(headers)
    if len(align) != len(headers) or any(len(r) != len(headers) for r in rows):
        raise ValueError("every row and the alignment need one entry per header")
    rule = {"l": ":---", "r": "---:", "c": ":---:"}
    lines = ["| " + " | ".join(cell(h) for h in headers) + " |",
             "|" + "|".join(rule[a] for a in align) + "|"]
    lines += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def pct(numerator, denominator, digits=1):
    """'87.5 %' (or '-' without a denominator)."""
    if not denominator:
        return "-"
    return "%.*f %%" % (digits, 100.0 * numerator / denominator)


def fmt_duration(seconds):
    """'1h02m', '4m05s', '12.3s'."""
    if seconds is None:
        return "-"
    seconds = float(seconds)
    if seconds >= 3600:
        return "%dh%02dm" % (seconds // 3600, (seconds % 3600) // 60)
    if seconds >= 60:
        return "%dm%02ds" % (seconds // 60, seconds % 60)
    return "%.1fs" % seconds


def eta(elapsed_per_item, done, total):
    """Remaining wall seconds from the mean time of the items done so far (None before the first)."""
    if done <= 0 or not elapsed_per_item:
        return None
    return sum(elapsed_per_item) / len(elapsed_per_item) * max(0, total - done)


def shorten(text, length=90):
    """One line of at most `length` characters."""
    text = " ".join(str(text).split())
    return text if len(text) <= length else text[: length - 3] + "..."


def machine_info():
    """Where a run happened: processors usable (nproc), CPU model, kernel, Python, host name, date."""
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.lower().startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        nproc = len(os.sched_getaffinity(0))  # what nproc prints: the processors this process may use
    except AttributeError:
        nproc = os.cpu_count()
    return {
        "nproc": nproc,
        "cpu_model": model,
        "kernel": platform.release(),
        "python": platform.python_version(),
        "host": platform.node(),
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
    }


def report_header(title, command_line, machine, wall_time, extra=None):
    """The common head of every report.md: title, reproducing command, machine, date, wall time."""
    lines = ["# %s" % title, "", "Reproduce with:", "", "```", command_line, "```", ""]
    rows = [
        ["machine", "%s processors (nproc), %s, Linux %s" % (machine["nproc"], machine["cpu_model"],
                                                              machine["kernel"])],
        ["date", machine["date"]],
        ["wall time", fmt_duration(wall_time)],
    ]
    for key, value in (extra or {}).items():
        rows.append([key, value])
    lines.append(markdown_table(["run", ""], rows))
    return "\n".join(lines) + "\n"


def safe_name(text):
    """A file-name-safe version of text."""
    return re.sub(r"[^A-Za-z0-9_.+-]+", "_", text).strip("_") or "x"


# ----------------------------------------------------------------------------------------------------------------------
# Images and point clouds (numpy)
# ----------------------------------------------------------------------------------------------------------------------


def debayer_bggr8(raw):
    """Half-resolution RGB of a bayer_bggr8 mosaic (numpy uint8 H x W, H and W even): each 2 x 2 cell
    B G / G R gives one pixel, green the mean of its two samples. Crude but faithful: no interpolation artefacts."""
    import numpy as np

    raw = np.asarray(raw)
    h, w = raw.shape[0] // 2 * 2, raw.shape[1] // 2 * 2
    raw = raw[:h, :w].astype(np.uint16)
    b = raw[0::2, 0::2]
    g = (raw[0::2, 1::2] + raw[1::2, 0::2]) // 2
    r = raw[1::2, 1::2]
    return np.stack([r, g, b], axis=-1).astype(np.uint8)


def cloud_xyz(data, point_step, offsets, count, is_bigendian=False):
    """N x 3 float array of the x, y, z fields of a PointCloud2's data (float32 fields at the given byte offsets),
    finite points only."""
    import numpy as np

    dtype = np.dtype({"names": ["x", "y", "z"], "formats": [(">" if is_bigendian else "<") + "f4"] * 3,
                      "offsets": list(offsets), "itemsize": point_step})
    arr = np.frombuffer(bytes(data), dtype=dtype, count=count)
    xyz = np.stack([arr["x"], arr["y"], arr["z"]], axis=-1).astype(np.float64)
    return xyz[np.all(np.isfinite(xyz), axis=1)]


def quaternion_matrix(q):
    """3 x 3 rotation (numpy) of a unit quaternion (x, y, z, w)."""
    import numpy as np

    x, y, z, w = q
    n = math.sqrt(x * x + y * y + z * z + w * w) or 1.0
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


# ----------------------------------------------------------------------------------------------------------------------
# Figures (matplotlib, Agg)
# ----------------------------------------------------------------------------------------------------------------------


def _pyplot():
    """matplotlib.pyplot on the Agg backend (no display; imported only when a figure is drawn)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_basin(trials, radii, path, centre=WORKSPACE_CENTRE, title="Basin of attraction (soup can, TOP pregrasp)",
               can_diameter=0.065, target=0.10):
    """Figure 6 of the paper: can positions tried (green: picked up, red: not), the polygon through each
    direction's success radius, the target circle, and the gripper at the pregrasp (palm centre, fingertip pads
    across world y, the stereo camera 10 cm towards +x as in pr2_gripper.urdf at the top pregrasp)."""
    plt = _pyplot()
    from matplotlib.patches import Circle, Rectangle

    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    for t in trials:
        x, y = centre[0] + t["offset"][0], centre[1] + t["offset"][1]
        ok = bool(t["success"])
        ax.add_patch(Circle((x, y), can_diameter / 2, facecolor=("#2ca02c" if ok else "#d62728"), alpha=0.18,
                            edgecolor="none"))
        ax.plot(x, y, "o" if ok else "x", color=("#2ca02c" if ok else "#d62728"), ms=6, mew=2)
    poly = radius_polygon(radii, centre)
    ax.plot([p[0] for p in poly], [p[1] for p in poly], "-", color="#b00000", lw=2, label="success radius polygon")
    ax.add_patch(Circle(centre, target, fill=False, ls="--", color="grey", lw=1,
                        label="target radius %.0f cm" % (100 * target)))
    # The gripper seen from above at the top pregrasp: palm, the two fingertip pads across y, the camera towards +x.
    ax.add_patch(Rectangle((centre[0] - 0.02, centre[1] - 0.05), 0.04, 0.10, fill=False, color="black", lw=1.5))
    for side in (-1, 1):
        ax.add_patch(Rectangle((centre[0] - 0.012, centre[1] + side * 0.045 - 0.004), 0.024, 0.008, color="black"))
    ax.plot(centre[0], centre[1], "k+", ms=14, mew=2, label="pregrasp centre")
    ax.plot(centre[0] + 0.10, centre[1], "ks", ms=7, label="gripper camera")
    ax.plot([], [], "o", color="#2ca02c", label="picked up")
    ax.plot([], [], "x", color="#d62728", mew=2, label="not picked up")
    reach = max([math.hypot(*t["offset"]) for t in trials] + [target]) + 0.05
    ax.set_xlim(centre[0] - reach, centre[0] + reach)
    ax.set_ylim(centre[1] - reach, centre[1] + reach)
    ax.set_aspect("equal")
    ax.set_xlabel("world x (m), away from the robot")
    ax.set_ylabel("world y (m), robot's left")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=7, framealpha=0.8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def save_rgb(image, path, title=None):
    """Saves an H x W x 3 (or H x W grey) uint8 image as PNG with matplotlib, optionally titled."""
    plt = _pyplot()
    h, w = image.shape[:2]
    fig = plt.figure(figsize=(w / 100.0, h / 100.0 + (0.3 if title else 0.0)), dpi=100)
    ax = fig.add_axes([0, 0, 1, h / (h + (30.0 if title else 0.0))])
    ax.imshow(image, cmap="gray" if image.ndim == 2 else None, interpolation="nearest")
    ax.axis("off")
    if title:
        fig.text(0.5, 1.0 - 15.0 / (h + 30.0), title, ha="center", va="center", fontsize=9)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def gripper_outline(position, quaternion, fingertip_offset=0.186, opening=0.09, pad_length=0.04):
    """Line segments (pairs of 3D points) drawing the gripper at a pose of G: the axis from the palm to the
    fingertips (Gx, approach) and the two fingertip pads at +-opening/2 along Gy."""
    import numpy as np

    R = quaternion_matrix(quaternion)
    p = np.asarray(position, dtype=float)
    gx, gy = R[:, 0], R[:, 1]
    tip = p + fingertip_offset * gx
    segments = [(p, tip - pad_length * gx)]
    for side in (-1, 1):
        a = tip - pad_length * gx + side * 0.5 * opening * gy
        b = tip + side * 0.5 * opening * gy
        segments.append((a, b))
        segments.append((tip - pad_length * gx, a))
    return segments


def plot_cloud_with_grasp(points, grasp, path, title="Gripper stereo cloud and the chosen grasp", max_points=25000,
                          crop=0.2, fingertip_offset=0.186):
    """Top view and a 3D view of a cloud (N x 3, base_footprint) with a grasp pose of G drawn as its axes
    (Gx red: approach, Gy green: between the fingertips, Gz blue) and the gripper's outline (palm to fingertips, the
    two pads). grasp: {'position': [x, y, z], 'orientation': [x, y, z, w]} or None. crop: only points within this
    horizontal distance (m) of the fingertips (0: all)."""
    import numpy as np

    plt = _pyplot()
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    if grasp and crop:
        # The camera sees half the table: keep what is near the fingertips, where the grasp is decided.
        R = quaternion_matrix(grasp["orientation"])
        tip = np.asarray(grasp["position"], dtype=float) + fingertip_offset * R[:, 0]
        pts = pts[np.hypot(pts[:, 0] - tip[0], pts[:, 1] - tip[1]) <= crop]
    if len(pts) > max_points:  # a fixed stride, not random: the same cloud gives the same figure
        pts = pts[:: int(math.ceil(len(pts) / float(max_points)))]
    fig = plt.figure(figsize=(12, 5.5))
    ax2 = fig.add_subplot(1, 2, 1)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    if len(pts):
        ax2.scatter(pts[:, 0], pts[:, 1], c=pts[:, 2], s=1, cmap="viridis")
        ax3.scatter(pts[:, 0], pts[:, 1], pts[:, 2], c=pts[:, 2], s=0.5, cmap="viridis")
    if grasp:
        R = quaternion_matrix(grasp["orientation"])
        p = np.asarray(grasp["position"], dtype=float)
        for k, colour in enumerate(("r", "g", "b")):
            e = p + 0.08 * R[:, k]
            ax2.plot([p[0], e[0]], [p[1], e[1]], colour, lw=2)
            ax3.plot([p[0], e[0]], [p[1], e[1]], [p[2], e[2]], colour, lw=2)
        for a, b in gripper_outline(grasp["position"], grasp["orientation"]):
            ax2.plot([a[0], b[0]], [a[1], b[1]], "k-", lw=1.5)
            ax3.plot([a[0], b[0]], [a[1], b[1]], [a[2], b[2]], "k-", lw=1.5)
        ax2.plot(p[0], p[1], "ko", ms=4)
        tip = p + fingertip_offset * R[:, 0]
        ax2.plot(tip[0], tip[1], "k+", ms=10)
    ax2.set_aspect("equal", adjustable="datalim")
    ax2.set_xlabel("x (m)")
    ax2.set_ylabel("y (m)")
    ax2.set_title("top view (colour: z)%s" % (", within %.0f cm of the fingertips (+)" % (100 * crop)
                                               if grasp and crop else ""))
    ax2.grid(True, alpha=0.3)
    ax3.set_xlabel("x")
    ax3.set_ylabel("y")
    ax3.set_zlabel("z")
    ax3.set_title("3D (G axes: x red, y green, z blue)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_table(scene, path, final=None, title="Scene", centre=WORKSPACE_CENTRE):
    """Top view of a scene's object footprints at their start poses (from the scene dict), labelled, with the
    workspace centre; with a final truth snapshot, objects that left the table are hatched with their end location
    written beside them, and objects that moved are joined to a cross where they ended."""
    plt = _pyplot()
    from matplotlib.patches import Circle, Polygon

    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    for o in scene.get("objects") or []:
        try:
            parts = object_footprint(o)
        except ValueError:
            continue
        gone = final is not None and o["name"] in final and final[o["name"]]["location"] != "ON_TABLE"
        colour = o.get("colour", [0.6, 0.6, 0.6])
        for poly in parts:
            ax.add_patch(Polygon(poly, closed=True, facecolor=colour, edgecolor="black", alpha=0.35 if gone else 0.8,
                                 hatch="//" if gone else None))
        x, y = o["pose"]["xyz"][:2]
        label = o["name"] + ("\n-> %s" % final[o["name"]]["location"] if gone else "")
        ax.text(x, y, label, ha="center", va="center", fontsize=6)
        if final is not None and o["name"] in final:
            # Where it ended (footprints are drawn at the scene's start poses): a cross, if within the view.
            fx, fy = final[o["name"]]["xyz"][:2]
            if math.hypot(fx - x, fy - y) > 0.01 and abs(fx - centre[0]) < 0.22 and abs(fy - centre[1]) < 0.22:
                ax.plot([x, fx], [y, fy], ":", color="black", lw=0.8)
                ax.plot(fx, fy, "kx", ms=6)
    ax.plot(centre[0], centre[1], "k+", ms=12, mew=2)
    ax.add_patch(Circle(centre, 0.10, fill=False, ls="--", color="grey"))
    ax.set_xlim(centre[0] - 0.22, centre[0] + 0.22)
    ax.set_ylim(centre[1] - 0.22, centre[1] + 0.22)
    ax.set_aspect("equal")
    ax.set_xlabel("world x (m)")
    ax.set_ylabel("world y (m)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_bars(labels, series, path, title, ylabel, ymax=None):
    """Grouped bar chart: series = [(legend, [value per label]), ...]; None values are left out."""
    import numpy as np

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(max(6.0, 0.6 * len(labels) * max(1, len(series))), 4.0))
    x = np.arange(len(labels))
    width = 0.8 / max(1, len(series))
    for k, (legend, values) in enumerate(series):
        xs = [x[i] + (k - (len(series) - 1) / 2.0) * width for i, v in enumerate(values) if v is not None]
        ys = [v for v in values if v is not None]
        ax.bar(xs, ys, width, label=legend)
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel(ylabel)
    if ymax is not None:
        ax.set_ylim(0, ymax)
    ax.set_title(title)
    ax.grid(True, axis="y", alpha=0.3)
    if len(series) > 1:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
