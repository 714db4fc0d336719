"""Tests of clutterbench_client: python -m unittest discover -s python/tests"""
import io
import json
import math
import os
import struct
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))

import numpy as np

import clutterbench_client as cc
from clutterbench_client import Candidate, EndOfStream, Intrinsics, Observation, ProtocolError


def harness_hello(protocol=1):
    return {"type": "hello", "protocol": protocol, "harness": "clutterbench", "version": "0.1.0", "commit": "abc", "worker": 0}


def plan_message(trial=3, h=4, w=5):
    """A small plan message as the harness would send it: (header, arrays)."""
    rng = np.random.default_rng(trial)
    depth = rng.uniform(0.5, 1.0, size=(h, w)).astype(np.float32)
    depth[0, 0] = 0.0
    mask = np.full((h, w), -1, dtype=np.int32)
    mask[1:3, 1:4] = 2
    mask[3, :] = 5
    wfc = np.eye(4)
    wfc[:3, 3] = [0.1, -0.2, 1.0]
    header = {
        "type": "plan",
        "protocol": 1,
        "scenario": "block-normal",
        "trial": trial,
        "seed": 1234567890123,
        "budget": 100,
        "table_height": 0.0,
        "intrinsics": {"width": w, "height": h, "fx": 554.3, "fy": 554.3, "cx": 2.0, "cy": 1.5},
        "world_from_camera": wfc.tolist(),
        "target_instances": [2, 5],
        "cloud_instances": [2, 5],
    }
    intr = Intrinsics.from_json(header["intrinsics"])
    arrays = [
        ("depth", depth),
        ("rgb", rng.integers(0, 256, size=(h, w, 3), dtype=np.uint8)),
        ("instance_mask", mask),
        ("cloud_2", cc.backproject(depth, intr, wfc, mask == 2)),
        ("cloud_5", cc.backproject(depth, intr, wfc, mask == 5)),
    ]
    return header, arrays


def encode(*messages):
    return b"".join(cc.encode_message(h, a) for h, a in messages)


def replies(data):
    """Every message in ``data`` (the planner's output)."""
    s = io.BytesIO(data)
    out = []
    while True:
        try:
            h, a = cc.read_message(s)
        except EndOfStream:
            return out
        assert a == {}, "replies carry no arrays"
        out.append(h)


class FramingTest(unittest.TestCase):
    def test_round_trip_of_every_dtype(self):
        arrays = [
            ("f4", np.array([[0.0, 1.5, -2.25], [np.float32(1e-30), 3.4e38, 7.0]], dtype=np.float32)),
            ("u1", np.arange(24, dtype=np.uint8).reshape(2, 4, 3)),
            ("i4", np.array([[-1, 0], [2**31 - 1, -(2**31)]], dtype=np.int32)),
            ("f8", np.array([[0.1, 0.2, 0.30000000000000004], [math.pi, -0.0, 5e-324]])),
            ("empty", np.zeros((0, 3))),
            ("big_endian", np.array([1.0, 2.0], dtype=">f8")),
            ("fortran", np.asfortranarray(np.arange(6, dtype=np.float64).reshape(2, 3))),
        ]
        header = {"type": "plan", "seed": 2**63 + 1, "x": 0.1 + 0.2, "n": np.float64(1) / 3, "k": np.int64(7)}
        s = io.BytesIO()
        cc.write_message(s, header, arrays)
        cc.write_message(s, {"type": "bye"})
        s.seek(0)
        h, got = cc.read_message(s)
        self.assertEqual(list(got), [n for n, _ in arrays])
        for name, a in arrays:
            self.assertEqual(got[name].dtype, a.dtype.newbyteorder("<"), name)
            self.assertTrue(got[name].flags.c_contiguous)
            np.testing.assert_array_equal(got[name], a, err_msg=name)
        self.assertEqual(got["f8"].tobytes(), arrays[3][1].tobytes())  # bit for bit (-0.0, denormals)
        self.assertEqual(h["seed"], 2**63 + 1)
        self.assertEqual(h["x"], 0.1 + 0.2)
        self.assertEqual(h["n"], 1 / 3)
        self.assertEqual(h["k"], 7)
        self.assertEqual([e["dtype"] for e in h["arrays"][:4]], ["<f4", "|u1", "<i4", "<f8"])
        self.assertEqual(h["arrays"][0]["shape"], [2, 3])
        self.assertEqual(cc.read_message(s), ({"type": "bye"}, {}))
        with self.assertRaises(EndOfStream):
            cc.read_message(s)

    def test_wire_format(self):
        a = np.array([1.0, 2.0], dtype=np.float32)
        data = cc.encode_message({"type": "x"}, [("a", a)])
        line, rest = data.split(b"\n", 1)
        h = json.loads(line)
        self.assertEqual(h["arrays"], [{"name": "a", "dtype": "<f4", "shape": [2], "nbytes": len(rest)}])
        self.assertEqual(rest[:8], b"\x93NUMPY\x01\x00")  # .npy format 1.0
        np.testing.assert_array_equal(np.load(io.BytesIO(rest)), a)
        self.assertEqual(cc.encode_message({"type": "bye"}), b'{"type":"bye"}\n')
        self.assertEqual(cc.encode_message({"type": "bye", "arrays": []}), b'{"type":"bye"}\n')

    def test_nan_is_sent_as_a_token(self):
        self.assertEqual(cc.encode_message({"v": [float("nan"), float("inf")]}), b'{"v":[NaN,Infinity]}\n')

    def test_truncated_and_bad_input(self):
        h, arrays = plan_message()
        data = cc.encode_message(h, arrays)
        line_end = data.index(b"\n") + 1
        for cut in (5, line_end - 1, line_end, line_end + 10, len(data) - 1):
            with self.assertRaises(ProtocolError, msg=f"cut at {cut}") as ctx:
                cc.read_message(io.BytesIO(data[:cut]))
            self.assertNotIsInstance(ctx.exception, EndOfStream)
            self.assertIn("truncated", str(ctx.exception))
        for bad in (b"this is not json\n", b"[1, 2]\n", b'{"a": \n', b"\xff\xfe\n", b'{"arrays": [{"name": "x"}]}\n'):
            with self.assertRaises(ProtocolError, msg=bad):
                cc.read_message(io.BytesIO(bad))
        # nbytes that does not match the .npy inside
        blob = cc.encode_message({}, [("a", np.zeros(3))])
        line, rest = blob.split(b"\n", 1)
        h = json.loads(line)
        h["arrays"][0]["nbytes"] += 8
        with self.assertRaises(ProtocolError):
            cc.read_message(io.BytesIO(json.dumps(h).encode() + b"\n" + rest + b"\0" * 8))
        h["arrays"][0]["nbytes"] -= 8
        h["arrays"][0]["dtype"] = "<f4"
        with self.assertRaises(ProtocolError):
            cc.read_message(io.BytesIO(json.dumps(h).encode() + b"\n" + rest))

    def test_observation_from_message_and_load(self):
        h, arrays = plan_message()
        obs = Observation.from_message(*cc.read_message(io.BytesIO(cc.encode_message(h, arrays))))
        self.assertEqual((obs.scenario, obs.trial, obs.seed, obs.budget), ("block-normal", 3, 1234567890123, 100))
        self.assertEqual(obs.intrinsics, Intrinsics(5, 4, 554.3, 554.3, 2.0, 1.5))
        self.assertEqual(obs.world_from_camera.shape, (4, 4))
        self.assertEqual(obs.depth.dtype, np.float32)
        self.assertEqual(obs.rgb.shape, (4, 5, 3))
        self.assertEqual(obs.instance_mask.dtype, np.int32)
        self.assertEqual(sorted(obs.clouds), [2, 5])
        self.assertEqual(obs.clouds[5].shape, (5, 3))
        self.assertEqual(obs.visible_targets(), [2, 5])
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "observation.msg"), "wb") as f:
                cc.write_message(f, h, arrays)
            loaded = cc.load_observation(d)
        np.testing.assert_array_equal(loaded.clouds[2], obs.clouds[2])
        with self.assertRaises(ProtocolError):
            Observation.from_message(h, {n: a for n, a in arrays if n != "cloud_5"})


class GeometryTest(unittest.TestCase):
    def test_quaternion_matrix_round_trip(self):
        rng = np.random.default_rng(0)
        qs = list(rng.normal(size=(50, 4)))
        # 180-degree turns and the identity: the branches where naive formulas break
        qs += [np.array(q, dtype=float) for q in ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 1, 1, 0], [1e-9, 0, 0.6, 0.8])]
        for q in qs:
            q = q / np.linalg.norm(q)
            if q[0] < 0:
                q = -q
            R = cc.quat_wxyz_to_matrix(q)
            np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
            self.assertAlmostEqual(np.linalg.det(R), 1.0, places=12)
            back = cc.matrix_to_quat_wxyz(R)
            self.assertGreaterEqual(back[0], 0.0)
            self.assertAlmostEqual(np.linalg.norm(back), 1.0, places=14)
            if q[0] > 1e-6:
                np.testing.assert_allclose(back, q, atol=1e-12)
            else:  # w = 0: q and -q are the same rotation
                self.assertAlmostEqual(abs(np.dot(back, q)), 1.0, places=12)
            np.testing.assert_allclose(cc.quat_wxyz_to_matrix(back), R, atol=1e-12)
        # a known one: 90 degrees about z
        R = cc.quat_wxyz_to_matrix([math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4)])
        np.testing.assert_allclose(R, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)

    def test_tcp_pose_is_orthonormal_and_right_handed(self):
        rng = np.random.default_rng(1)
        for _ in range(20):
            p, a, c = rng.normal(size=(3, 3))
            T = cc.tcp_pose(p, a, c)
            R = T[:3, :3]
            np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
            self.assertAlmostEqual(np.linalg.det(R), 1.0, places=12)
            np.testing.assert_allclose(R[:, 2], a / np.linalg.norm(a), atol=1e-12)  # +z = approach
            self.assertAlmostEqual(float(np.dot(R[:, 1], c)), float(np.linalg.norm(c - np.dot(c, R[:, 2]) * R[:, 2])), places=12)
            np.testing.assert_allclose(R[:, 0], np.cross(R[:, 1], R[:, 2]), atol=1e-12)
            np.testing.assert_array_equal(T[:3, 3], p)
            np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
        T = cc.tcp_pose([0, 0, 0.1], [0, 0, -2], [1, 0, 0.5])  # top-down, closing along world x
        np.testing.assert_allclose(T[:3, :3], [[0, 1, 0], [1, 0, 0], [0, 0, -1]], atol=1e-15)
        with self.assertRaises(ValueError):
            cc.tcp_pose([0, 0, 0], [0, 0, 1], [0, 0, -3])
        with self.assertRaises(ValueError):
            cc.tcp_pose([0, 0, 0], [0, 0, 0], [1, 0, 0])

    def test_candidate_from_pose(self):
        T = cc.tcp_pose([0.1, 0.2, 0.3], [0, 0, -1], [0, 1, 0])
        c = Candidate.from_pose(T, 0.05, 2, score=0.5, sampler="x")
        j = c.to_json()
        self.assertEqual(j["position"], [0.1, 0.2, 0.3])
        np.testing.assert_allclose(cc.quat_wxyz_to_matrix(j["quaternion_wxyz"]), T[:3, :3], atol=1e-15)
        self.assertEqual((j["width"], j["instance"], j["score"], j["sampler"]), (0.05, 2, 0.5, "x"))
        self.assertTrue(all(type(v) is float for v in j["position"] + j["quaternion_wxyz"]))
        self.assertNotIn("sampler", Candidate([0, 0, 0], [1, 0, 0, 0], 0.01, np.int64(1)).to_json())
        self.assertIs(type(Candidate([0, 0, 0], [1, 0, 0, 0], 0.01, np.int64(1)).to_json()["instance"]), int)

    def test_backproject_against_a_hand_computed_pixel(self):
        intr = Intrinsics(width=4, height=3, fx=100.0, fy=200.0, cx=1.5, cy=1.0)
        depth = np.zeros((3, 4), dtype=np.float32)
        depth[2, 3] = 2.0  # row v = 2, column u = 3
        depth[0, 1] = 0.5
        wfc = np.array([[0, -1, 0, 1.0], [1, 0, 0, 2.0], [0, 0, 1, 3.0], [0, 0, 0, 1]], dtype=float)  # 90 deg about z
        # pixel centre: x = (3 + 0.5 - 1.5) / 100 * 2 = 0.04, y = (2 + 0.5 - 1) / 200 * 2 = 0.015, z = 2
        # world = R @ [0.04, 0.015, 2] + t = [-0.015 + 1, 0.04 + 2, 2 + 3]
        mask = np.zeros((3, 4), dtype=bool)
        mask[2, 3] = True
        pts = cc.backproject(depth, intr, wfc, mask)
        np.testing.assert_allclose(pts, [[0.985, 2.04, 5.0]], atol=1e-15)
        # the textbook (u - cx) * z / fx: x = 1.5 / 100 * 2 = 0.03, y = 1 / 200 * 2 = 0.01
        np.testing.assert_allclose(cc.backproject(depth, intr, wfc, mask, pixel_offset=0.0), [[0.99, 2.03, 5.0]], atol=1e-15)
        # without a mask: every pixel with depth, row-major order ((0, 1) first)
        all_pts = cc.backproject(depth, intr, wfc)
        self.assertEqual(all_pts.shape, (2, 3))
        self.assertEqual(all_pts.dtype, np.float64)
        np.testing.assert_allclose(all_pts[1], pts[0])
        x0, y0 = (1 + 0.5 - 1.5) / 100 * 0.5, (0 + 0.5 - 1) / 200 * 0.5
        np.testing.assert_allclose(all_pts[0], [-y0 + 1, x0 + 2, 3.5], atol=1e-15)


class ServeTest(unittest.TestCase):
    def run_session(self, plan_fn, data, **kw):
        out = io.BytesIO()
        cc.serve(plan_fn, stdin=io.BytesIO(data), stdout=out, **kw)
        return replies(out.getvalue())

    def test_full_session(self):
        seen = []

        def plan(obs):
            seen.append(obs.trial)
            if obs.trial == 7:
                raise RuntimeError("no luck on trial 7")
            T = cc.tcp_pose(obs.clouds[2].mean(axis=0), [0, 0, -1], [1, 0, 0])
            return [Candidate.from_pose(T, 0.04, 2, score=0.75, sampler="test"), Candidate([np.float32(0.5), 0.0, 0.1], [1.0, 0, 0, 0], 0.1 + 0.2, 5)]

        data = encode((harness_hello(), []), plan_message(3), plan_message(7), plan_message(8), ({"type": "bye"}, []), ({"type": "plan"}, []))
        got = self.run_session(plan, data, name="t", version="2", settings={"k": 3})
        self.assertEqual(seen, [3, 7, 8])  # nothing after bye
        self.assertEqual(got[0], {"type": "hello", "protocol": 1, "name": "t", "version": "2", "settings": {"k": 3}})
        self.assertEqual(got[1]["type"], "candidates")
        c0, c1 = got[1]["candidates"]
        self.assertEqual(c0["instance"], 2)
        self.assertEqual((c0["score"], c0["sampler"], c0["width"]), (0.75, "test", 0.04))
        self.assertEqual(c1, {"position": [0.5, 0.0, 0.1], "quaternion_wxyz": [1.0, 0.0, 0.0, 0.0], "width": 0.30000000000000004, "instance": 5, "score": 0.0})
        self.assertEqual(got[2], {"type": "error", "message": "RuntimeError: no luck on trial 7"})
        self.assertEqual(got[3]["type"], "candidates")  # still serving after the error
        self.assertEqual(len(got), 4)

    def test_eof_ends_the_session_and_settings_default(self):
        got = self.run_session(lambda obs: [], encode((harness_hello(), []), plan_message(1)), name="e")
        self.assertEqual(got, [{"type": "hello", "protocol": 1, "name": "e", "version": "0", "settings": {}}, {"type": "candidates", "candidates": []}])

    def test_floats_round_trip_exactly(self):
        vals = [0.1, 1 / 3, 2.0 ** -1074, 1e300, -0.0, float(np.float32(0.1)), 0.123456789012345678]
        cand = Candidate(vals[:3], vals[3:7], np.float64(0.07), 2, score=np.float32(0.25))
        got = self.run_session(lambda obs: [cand], encode((harness_hello(), []), plan_message(1)), name="f")
        c = got[1]["candidates"][0]
        self.assertEqual(struct.pack("<7d", *vals), struct.pack("<7d", *(c["position"] + c["quaternion_wxyz"])))

    def test_nan_is_sent_not_rejected(self):
        cand = Candidate([float("nan"), 0, 0], [1, 0, 0, 0], 0.04, 2)
        out = io.BytesIO()
        cc.serve(lambda obs: [cand], "n", stdin=io.BytesIO(encode((harness_hello(), []), plan_message(1))), stdout=out)
        self.assertIn(b'"position":[NaN,0.0,0.0]', out.getvalue())

    def test_other_protocol_gets_an_error(self):
        got = self.run_session(lambda obs: [], encode((harness_hello(protocol=2), []), plan_message(1)), name="p")
        self.assertEqual(len(got), 1)
        self.assertEqual(got[0]["type"], "error")
        self.assertIn("protocol", got[0]["message"])

    def test_bad_return_value_is_an_error_reply(self):
        got = self.run_session(lambda obs: None, encode((harness_hello(), []), plan_message(1)), name="r")
        self.assertEqual(got[1]["type"], "error")
        self.assertTrue(got[1]["message"].startswith("TypeError: "))


if __name__ == "__main__":
    unittest.main()
