"""The Python client against a real `cogddn serve` (started here on a free loopback port):
a whole episode driven through Env, a knowledge-base edit with a conflict, an evaluation
polled to its end, the error paths, and a check that every operation in /v1/openapi.json has
a client method.

    COGDDN_EXE=build/cli/cogddn PYTHONPATH=clients/python python3 -m unittest tests/python/test_client.py
"""
import json
import os
import re
import shutil
import subprocess
import tempfile
import threading
import unittest

import cogddn

EXE = os.environ.get("COGDDN_EXE", "build/cli/cogddn")


class Server:
    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="cogddn-python-")
        self.proc = subprocess.Popen(
            [EXE, "serve", "--port", "0", "--kb", os.path.join(self.dir, "kb.sqlite"), "--runs",
             os.path.join(self.dir, "runs"), "--primitives"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.output = []
        self.url = None
        found = threading.Event()

        def read():
            for line in self.proc.stdout:
                self.output.append(line)
                m = re.search(r"studio and API at (http://[^\s/]+)/", line)
                if m and not self.url:
                    self.url = m.group(1)
                    found.set()
            found.set()

        threading.Thread(target=read, daemon=True).start()
        if not found.wait(120) or not self.url:
            self.stop()
            raise RuntimeError("the server did not start:\n" + "".join(self.output))

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.proc.stdout.close()
        shutil.rmtree(self.dir, ignore_errors=True)


class ClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = Server()
        cls.client = cogddn.Client(cls.server.url)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_a_whole_episode_from_python(self):
        env = cogddn.Env(self.client, demand="I am thirsty", max_steps=12, depth=True)
        obs, info = env.reset(seed=3)
        self.assertEqual(info["step"], 0)
        rgb, depth = obs["rgb"], obs["depth"]
        self.assertEqual(rgb.dtype, "uint8")
        self.assertEqual(len(rgb.data), rgb.width * rgb.height * 3)
        self.assertEqual(rgb.shape, (rgb.height, rgb.width, 3))
        self.assertEqual(len(depth.data), depth.width * depth.height * 4)
        # The raw frame is the PNG's pixels (same size; a real image, not one colour).
        self.assertTrue(self.client.image(env.run_id, 0, "rgb").startswith(b"\x89PNG"))
        self.assertTrue(self.client.image(env.run_id, 0, "truth").startswith(b"\x89PNG"))
        truth = self.client.truth(env.run_id, 0)
        self.assertEqual(truth["true_positives"] + truth["false_positives"] + truth["misses"],
                         len(truth["items"]))
        self.assertGreater(len(set(rgb.data[i:i + 3] for i in range(0, len(rgb.data), 300))), 4)
        steps, reward, terminated, truncated = 0, 0.0, False, False
        for action in ["RotateLeft", "MoveAhead", 2, "LookDown", "LookUp"]:
            obs, reward, terminated, truncated, info = env.step(action)
            steps += 1
            self.assertEqual(info["step"], steps)
            self.assertIn("action_success", info)
            self.assertFalse(terminated or truncated)
        obs, reward, terminated, truncated, info = env.step("Done", box=[10, 10, 60, 60])
        self.assertTrue(terminated)
        self.assertFalse(truncated)
        self.assertIn(reward, (0.0, 1.0))
        self.assertEqual(reward, 1.0 if info["nsr"] else 0.0)
        for key in ("nsr", "ssr", "spl"):
            self.assertIn(key, info)
        self.assertIn("reasoning", self.client.thought(env.run_id, 0))
        with self.assertRaises(cogddn.ApiError) as done:
            env.step("MoveAhead")
        self.assertEqual(done.exception.status, 409)
        run_id = env.run_id
        env.close()
        with self.assertRaises(cogddn.ApiError) as gone:
            self.client.get_run(run_id)
        self.assertEqual(gone.exception.status, 404)

    def test_the_agent_decides_and_the_records_carry_its_thought(self):
        run = self.client.create_run("I am thirsty", house={"seed": 2}, max_steps=10)
        answer = self.client.step(run["id"])
        self.assertEqual(answer["result"], "ok")
        self.assertGreaterEqual(answer["status"]["steps"], 1)
        records = self.client.steps(run["id"], 0, 1)["steps"]
        self.assertEqual(len(records), 1)
        self.assertTrue(records[0]["thought"]["reasoning"])
        self.client.reset(run["id"])
        self.assertEqual(self.client.get_run(run["id"])["steps"], 0)
        self.assertIn(run["id"], [r["id"] for r in self.client.list_runs()["runs"]])
        self.client.delete_run(run["id"])

    def test_a_knowledge_base_edit_and_a_conflict(self):
        entry = self.client.create_entry({
            "demand": "I am thirsty", "description": "A cup on the counter.",
            "reasoning": "Turn toward the cup.", "decision": ["RotateRight"], "tags": ["python"],
            "situation": {"process": "exploit", "target_categories": ["Cup"],
                          "target_bearing_deg": 20, "target_distance_m": 2,
                          "free_ahead_m": [2] * 9, "obstacle_flag": False, "horizon_deg": 0}})
        entry_id = entry["id"]
        self.assertEqual(entry["revision"], 1)
        edited = self.client.patch_entry(entry_id, {"reasoning": "Edited from Python."})
        self.assertEqual(edited["revision"], 2)
        with self.assertRaises(cogddn.ConflictError) as stale:
            self.client.patch_entry(entry_id, {"reasoning": "Stale."}, revision=1)
        self.assertEqual(stale.exception.status, 412)
        self.assertEqual(stale.exception.current_revision, 2)
        self.assertEqual(self.client.get_entry(entry_id)["reasoning"], "Edited from Python.")
        found = self.client.list_entries(q="Python")["entries"]
        self.assertIn(entry_id, [e["id"] for e in found])
        near = self.client.nearest_entries(entry["situation"], k=1)
        self.assertTrue(near)
        self.client.delete_entry(entry_id)
        with self.assertRaises(cogddn.ApiError) as gone:
            self.client.get_entry(entry_id)
        self.assertEqual(gone.exception.status, 404)

    def test_an_evaluation_polled_to_its_end(self):
        started = self.client.start_eval({"cells": ["unseen-unseen"], "episodes_per_cell": 2,
                                          "max_steps": 15, "primitives": True, "jobs": 1})
        polls = []
        results = self.client.wait_eval(started["id"], poll_s=0.2, timeout_s=300,
                                        progress=polls.append)
        self.assertTrue(polls)
        self.assertEqual(polls[-1]["progress"]["state"], "finished")
        self.assertEqual(len(results["results"]), 2)
        self.assertIn(started["id"], [e["id"] for e in self.client.list_evals()["evals"]])
        with self.assertRaises(cogddn.ApiError) as over:
            self.client.cancel_eval(started["id"])
        self.assertEqual(over.exception.status, 409)

    def test_errors_carry_the_status_type_and_message(self):
        with self.assertRaises(cogddn.ApiError) as missing:
            self.client.get_run("no-such-run")
        self.assertEqual((missing.exception.status, missing.exception.type), (404, "not_found"))
        self.assertIn("no-such-run", missing.exception.message)
        run = self.client.create_run("I am thirsty", house={"seed": 1})
        with self.assertRaises(cogddn.ApiError) as bad:
            self.client.step(run["id"], "Fly")
        self.assertEqual(bad.exception.status, 422)
        self.assertIn("Fly", bad.exception.message)
        self.client.delete_run(run["id"])
        with self.assertRaises(cogddn.ApiError) as refused:
            self.client.create_run("I want to ride a horse", house={"seed": 1})
        self.assertEqual(refused.exception.status, 422)
        with self.assertRaises(ValueError):
            self.client.image("x", 0, "thermal")
        with self.assertRaises(cogddn.ApiError) as down:
            cogddn.Client("http://127.0.0.1:9", timeout=5).health()
        self.assertEqual(down.exception.status, 0)
        self.assertEqual(self.client.health()["status"], "ok")

    def test_a_python_agent_is_scored_like_cogddn_eval(self):
        work = tempfile.mkdtemp(prefix="cogddn-score-")
        try:
            episodes = os.path.join(work, "episodes.json")
            builtin = os.path.join(work, "builtin")
            subprocess.run([EXE, "eval", "--cells", "unseen-unseen", "--episodes", "2",
                            "--max-steps", "8", "--primitives", "--quiet", "--episodes-out",
                            episodes, "--out", builtin], check=True, stdout=subprocess.DEVNULL)
            turns = {"n": 0}

            def agent(obs, info):  # turn three times, then select the middle of the view
                turns["n"] += 1
                if turns["n"] % 4:
                    return "RotateRight"
                w, h = obs["rgb"].width, obs["rgb"].height
                return ("Done", [w // 4, h // 4, 3 * w // 4, 3 * h // 4])

            out = os.path.join(work, "mine")
            summary = cogddn.score(self.client, agent, episodes, out, label="Turn and guess",
                                   cogddn=EXE)
            self.assertEqual(summary["label"], "Turn and guess")
            self.assertEqual(summary["episodes"], 2)
            self.assertEqual(summary["cells"]["unseen-unseen"]["episodes"], 2)
            self.assertTrue(summary["complete"])
            def lines(folder):
                with open(os.path.join(folder, "results.jsonl")) as f:
                    return [json.loads(line) for line in f]
            mine, theirs = lines(out), lines(builtin)
            self.assertEqual(len(mine), 2)
            self.assertEqual(set(mine[0]), set(theirs[0]), "the same results.jsonl fields")
            for m, t in zip(mine, theirs):
                self.assertEqual(m["episode"], t["episode"], "the same episodes")
                self.assertEqual(m["steps"], 4)
                self.assertTrue(m["called_done"])
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def test_every_operation_has_a_client_method(self):
        operations = set()
        for path, ops in self.client.openapi()["paths"].items():
            for method, op in ops.items():
                if method != "parameters":
                    operations.add(op["operationId"])
        documented = " ".join((getattr(cogddn.Client, name).__doc__ or "")
                              for name in dir(cogddn.Client) if not name.startswith("_"))
        missing = sorted(op for op in operations if not re.search(r"\b%s\b" % op, documented))
        self.assertEqual(missing, [], "operations without a client method")
        # ... and every operation a method names (camelCase ids in the docstrings) is in it.
        claimed = set(re.findall(r"\b[a-z]+[A-Z]\w*\b", documented)) | {"health", "openapi"}
        self.assertEqual(sorted(claimed - operations), [], "client methods naming unknown operations")
        self.assertGreaterEqual(len(operations), 30)


if __name__ == "__main__":
    unittest.main()
