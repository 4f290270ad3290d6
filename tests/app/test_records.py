"""The ROS 2 record of a real run, read back with independent readers: the ``mcap`` reader with
``mcap_ros2``'s decoder, and ``rosbags`` (its own CDR decoder and ROS 2 Humble message types)."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from semkin.app.orchestrator import RunArtifacts
from semkin.app.records import TOPIC_TYPES, write_record
from semkin.core.errors import SemkinError
from semkin.core.se3 import SE3
from semkin.robot import DEFAULT_ROBOT, fk


def _read(path: Path) -> tuple[dict[str, list[tuple[int, Any, bytes]]], dict[str, tuple[str, str]], Any]:
    by_topic: dict[str, list[tuple[int, Any, bytes]]] = defaultdict(list)
    schemas: dict[str, tuple[str, str]] = {}
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        for schema, channel, message, decoded in reader.iter_decoded_messages(log_time_order=False):
            by_topic[channel.topic].append((message.log_time, decoded, message.data))
            schemas[channel.topic] = (schema.name, schema.data.decode())
            assert schema.encoding == "ros2msg" and channel.message_encoding == "cdr"
    return by_topic, schemas, header


def _stamp_ns(header: Any) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def test_record_topics_types_counts_and_time_order(recorded_run: dict[str, Any]) -> None:
    by_topic, schemas, header = _read(recorded_run["record"])
    assert header.profile == "ros2"
    assert set(by_topic) == set(TOPIC_TYPES)
    for topic, (name, _) in schemas.items():
        assert name == TOPIC_TYPES[topic], topic
    # two observations (the first, and the verification after the place), each a scan of several
    # wrist views: one of each per view, one fused top-down SoM image and one marker array per scan
    views = recorded_run["report"].scan["plan"]["views"]
    assert views > 1
    for topic in ("/camera/color/image_raw", "/camera/color/som", "/camera/depth/image_raw",
                  "/camera/color/camera_info", "/camera/depth/camera_info"):
        assert len(by_topic[topic]) == 2 * views, topic
    for topic in ("/marks", "/workspace/som"):
        assert len(by_topic[topic]) == 2, topic
    for topic in ("/tf_static", "/plan", "/task_instance", "/report"):
        assert len(by_topic[topic]) == 1, topic
    # joint states at 100 Hz over the whole run, on the simulator's clock
    js = by_topic["/joint_states"]
    sim_s = recorded_run["report"].evaluation["after"]["time"]
    assert abs(len(js) - sim_s / 0.01) <= 2
    assert len(by_topic["/tf"]) == len(js)  # the robot's frames (and the marks) at every joint state
    for topic, msgs in by_topic.items():
        times = [t for t, _, _ in msgs]
        assert times == sorted(times), f"{topic}: log times not monotonic"
        for t, decoded, _ in msgs:
            h = getattr(decoded, "header", None)
            if h is not None:
                assert _stamp_ns(h) == t, topic
    assert np.all(np.diff([t for t, _, _ in js]) > 0)


def test_record_decoded_values(recorded_run: dict[str, Any]) -> None:
    by_topic, _, _ = _read(recorded_run["record"])
    report = recorded_run["report"]
    _, depth, _ = by_topic["/camera/depth/image_raw"][0]
    assert depth.encoding == "16UC1" and depth.is_bigendian == 0 and depth.step == 2 * depth.width
    mm = np.frombuffer(bytes(depth.data), dtype="<u2").reshape(depth.height, depth.width)
    # the observe pose looks down at the table from 0.62 m: millimetres, not metres
    assert 560 <= np.median(mm[mm > 0]) <= 640 and (mm > 0).mean() > 0.95
    _, rgb, _ = by_topic["/camera/color/image_raw"][0]
    assert rgb.encoding == "rgb8" and (rgb.height, rgb.width) == (480, 640) and len(rgb.data) == 480 * 640 * 3
    _, info, _ = by_topic["/camera/color/camera_info"][0]
    assert info.header.frame_id == "camera_color_optical_frame"
    assert info.k[0] == pytest.approx(DEFAULT_ROBOT.camera.fx) and info.k[2] == pytest.approx(320.0)
    _, js, _ = by_topic["/joint_states"][0]
    assert list(js.name[:6]) == list(DEFAULT_ROBOT.joint_names) and js.name[0] == "shoulder_pan_joint"
    # every mark of the first observation is labelled and has a tf frame
    _, marks, _ = by_topic["/marks"][0]
    texts = [m.text for m in marks.markers if m.type == 9]
    assert len(texts) == len(report.marks)
    assert {t.split(":")[0] for t in texts} == set(report.marks)
    assert marks.markers[0].action == 3  # DELETEALL first
    first_obs = by_topic["/marks"][0][0]
    for t, tf, _ in by_topic["/tf"]:
        frames = {e.child_frame_id for e in tf.transforms if e.child_frame_id.startswith("mark_")}
        if t < first_obs:
            assert not frames  # nothing is known before the first observation
        else:
            assert frames == {f"mark_{k}" for k in report.marks}
            break
    _, plan, _ = by_topic["/plan"][0]
    assert list(plan.joint_names) == list(DEFAULT_ROBOT.joint_names) and len(plan.points) > 10
    tfs = [p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in plan.points]
    assert np.all(np.diff(tfs) > 0)
    _, rep, _ = by_topic["/report"][0]
    assert '"status": "succeeded"' in rep.data
    _, inst, _ = by_topic["/task_instance"][0]
    assert "pick_and_place" in inst.data


def test_record_tf_tree_is_forward_kinematics(recorded_run: dict[str, Any]) -> None:
    """Composing /tf from base_link to tool0 at a joint state gives fk(q) of that state."""
    by_topic, _, _ = _read(recorded_run["record"])
    robot_tfs = [m for _, m, _ in by_topic["/tf"]]
    for k in (0, len(robot_tfs) // 2, len(robot_tfs) - 1):
        _, js, _ = by_topic["/joint_states"][k]
        tf = robot_tfs[k]
        assert _stamp_ns(tf.transforms[0].header) == _stamp_ns(js.header)
        edges = {t.child_frame_id: t for t in tf.transforms}
        frame, T = "tool0", SE3.identity()
        while frame != "base_link":
            e = edges[frame]
            r, p = e.transform.rotation, e.transform.translation
            T = SE3.from_quat([p.x, p.y, p.z], [r.w, r.x, r.y, r.z]) @ T
            frame = e.header.frame_id
        ref = fk(np.array(js.position[:6]))
        dt, dr = T.distance(ref)
        assert dt < 1e-9 and dr < 1e-7


def test_record_schemas_and_bytes_match_ros2_humble(recorded_run: dict[str, Any]) -> None:
    """Our .msg texts parse to ROS 2 Humble's own definitions, and rosbags' CDR decoder reads every message."""
    by_topic, schemas, _ = _read(recorded_run["record"])
    humble = get_typestore(Stores.ROS2_HUMBLE)
    for topic, (name, text) in schemas.items():
        types = get_types_from_msg(text, name)
        assert name in types
        for n, (consts, fields) in types.items():
            ref_consts, ref_fields = humble.fielddefs[n]
            assert list(consts) == list(ref_consts), n
            assert [(f[0], f[1]) for f in fields] == [(f[0], f[1]) for f in ref_fields], n
        _, _, data = by_topic[topic][0]
        msg = humble.deserialize_cdr(data, name)
        assert type(msg).__msgtype__ == name
    depth = humble.deserialize_cdr(by_topic["/camera/depth/image_raw"][0][2], "sensor_msgs/msg/Image")
    assert depth.encoding == "16UC1"
    qos = None
    with recorded_run["record"].open("rb") as f:
        summary = make_reader(f).get_summary()
        assert summary is not None
        for ch in summary.channels.values():
            if ch.topic == "/tf_static":
                qos = ch.metadata["offered_qos_profiles"]
    assert qos is not None and "durability: 1" in qos  # latched, as tf_static is in ROS


def test_record_refuses_a_name_without_mcap(tmp_path: Path, recorded_run: dict[str, Any]) -> None:
    with pytest.raises(SemkinError, match=r"\.mcap"):
        write_record(tmp_path / "run.bag", recorded_run["report"], RunArtifacts(), DEFAULT_ROBOT)
    assert not (tmp_path / "run.bag").exists()


def test_trajectory_json_in_the_run_folder(recorded_run: dict[str, Any]) -> None:
    import json

    out = recorded_run["out"]
    data = json.loads((out / "trajectory.json").read_text())
    assert data["joint_names"] == list(DEFAULT_ROBOT.joint_names)
    assert data["planned"] and data["executed"]
    assert {p["step"] for p in data["executed"]} == {1}
    assert len(data["executed"]) == len(data["planned"])  # every planned motion ran
    m = data["measured"]
    assert len(m["times_s"]) == len(m["q"]) == len(m["gripper_m"]) > 100
    assert [o["id"] for o in data["planning_scene"]][0] == "table"
    assert "trajectory.json" in recorded_run["report"].files


def test_record_opens_as_a_ros2_bag_with_rosbags(recorded_run: dict[str, Any]) -> None:
    """rosbags' bag reader (rosbag2's storage and QoS metadata, no ROS) opens the file as a ROS 2 bag."""
    from rosbags.highlevel import AnyReader

    by_topic, _, _ = _read(recorded_run["record"])
    with AnyReader([recorded_run["record"]], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        conns = {c.topic: c for c in reader.connections}
        assert {t: c.msgtype for t, c in conns.items()} == TOPIC_TYPES
        assert {t: c.msgcount for t, c in conns.items()} == {t: len(m) for t, m in by_topic.items()}
        depth = [reader.deserialize(raw, c.msgtype)
                 for c, _, raw in reader.messages(connections=[conns["/camera/depth/image_raw"]])]
        assert [d.encoding for d in depth] == ["16UC1"] * (2 * recorded_run["report"].scan["plan"]["views"])
        js = next(reader.deserialize(raw, c.msgtype)
                  for c, _, raw in reader.messages(connections=[conns["/joint_states"]]))
        assert js.name[2] == "elbow_joint"
