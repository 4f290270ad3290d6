"""ROS 2 message definitions (``.msg`` text, as in ROS 2 Humble's common_interfaces), for records
written without a ROS installation.

A schema in an MCAP file of the ``ros2`` profile (``ros2msg`` encoding) is the type's own ``.msg``
text followed by each type it depends on, once, as rosbag2 writes them::

    <text of pkg/msg/Name>
    ================================================================================
    MSG: geometry_msgs/Transform
    <text of geometry_msgs/msg/Transform>
    ...

Field types without a package (``Transform transform``) refer to the containing message's package.
"""

from __future__ import annotations

import re

from semkin.core.errors import SemkinError, choices

#: The .msg text of every type a record uses, keyed by ``pkg/msg/Name`` (comments left out).
MSG_TEXT: dict[str, str] = {
    "builtin_interfaces/msg/Time": "int32 sec\nuint32 nanosec\n",
    "builtin_interfaces/msg/Duration": "int32 sec\nuint32 nanosec\n",
    "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
    "std_msgs/msg/String": "string data\n",
    "std_msgs/msg/ColorRGBA": "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n",
    "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/msg/Point": "float64 x\nfloat64 y\nfloat64 z\n",
    "geometry_msgs/msg/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
    "geometry_msgs/msg/Pose": "Point position\nQuaternion orientation\n",
    "geometry_msgs/msg/Transform": "Vector3 translation\nQuaternion rotation\n",
    "geometry_msgs/msg/TransformStamped": "std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
    "tf2_msgs/msg/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
    "sensor_msgs/msg/JointState": (
        "std_msgs/Header header\n\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort\n"
    ),
    "sensor_msgs/msg/Image": (
        "std_msgs/Header header\n\nuint32 height\nuint32 width\n\nstring encoding\n\n"
        "uint8 is_bigendian\nuint32 step\nuint8[] data\n"
    ),
    "sensor_msgs/msg/CompressedImage": "std_msgs/Header header\n\nstring format\n\nuint8[] data\n",
    "sensor_msgs/msg/RegionOfInterest": (
        "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\n\nbool do_rectify\n"
    ),
    "sensor_msgs/msg/CameraInfo": (
        "std_msgs/Header header\n\nuint32 height\nuint32 width\n\nstring distortion_model\n\n"
        "float64[] d\n\nfloat64[9]  k\n\nfloat64[9]  r\n\nfloat64[12] p\n\n"
        "uint32 binning_x\nuint32 binning_y\n\nRegionOfInterest roi\n"
    ),
    "visualization_msgs/msg/UVCoordinate": "float32 u\nfloat32 v\n",
    "visualization_msgs/msg/MeshFile": "string filename\n\nuint8[] data\n",
    "visualization_msgs/msg/Marker": (
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\nint32 LINE_LIST=5\n"
        "int32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\nint32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\n"
        "int32 TRIANGLE_LIST=11\n\nint32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n\n"
        "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n"
        "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n"
        "bool frame_locked\n\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\n\n"
        "string texture_resource\nsensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\n\n"
        "string text\n\nstring mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n"
    ),
    "visualization_msgs/msg/MarkerArray": "Marker[] markers\n",
    "trajectory_msgs/msg/JointTrajectoryPoint": (
        "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\n"
        "builtin_interfaces/Duration time_from_start\n"
    ),
    "trajectory_msgs/msg/JointTrajectory": (
        "std_msgs/Header header\n\nstring[] joint_names\n\nJointTrajectoryPoint[] points\n"
    ),
}

PRIMITIVES = frozenset({"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
                        "uint32", "int64", "uint64", "string", "wstring"})
SEPARATOR = "=" * 80
_CONSTANT = re.compile(r"^\s*\S+\s+[A-Z][A-Z0-9_]*\s*=")


def dependencies(datatype: str) -> list[str]:
    """The complex types ``datatype``'s fields use, directly or not, each once, in first-use order."""
    out: list[str] = []
    todo = [datatype]
    while todo:
        name = todo.pop(0)
        for dep in _field_types(name):
            if dep != datatype and dep not in out:
                out.append(dep)
                todo.append(dep)
    return out


def msgdef(datatype: str) -> str:
    """The schema text of ``datatype`` (``pkg/msg/Name``) with its dependencies, as rosbag2 writes it."""
    parts = [_text(datatype).rstrip("\n")]
    for dep in dependencies(datatype):
        pkg, _, name = dep.split("/")
        parts.append(f"{SEPARATOR}\nMSG: {pkg}/{name}\n{_text(dep).rstrip(chr(10))}")
    return "\n".join(parts) + "\n"


def _text(datatype: str) -> str:
    try:
        return MSG_TEXT[datatype]
    except KeyError:
        raise SemkinError(f"no message definition for {datatype!r}; known: {choices(MSG_TEXT)}") from None


def _field_types(datatype: str) -> list[str]:
    pkg = datatype.split("/")[0]
    out: list[str] = []
    for raw in _text(datatype).splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line or _CONSTANT.match(line):
            continue
        ftype = re.sub(r"\[.*\]$", "", line.split()[0])
        ftype = ftype.split("<=")[0]
        if ftype in PRIMITIVES:
            continue
        if "/" in ftype:
            p, n = ftype.split("/")[0], ftype.split("/")[-1]
        else:
            p, n = pkg, ftype
        full = f"{p}/msg/{n}"
        if full not in out:
            out.append(full)
    return out
