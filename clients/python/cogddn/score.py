"""Scoring a Python agent like the builtin one: over the episodes of an episodes file
(`cogddn eval --episodes-out FILE`), into the same results.jsonl and summary.json that
`cogddn eval` writes, so its numbers sit in the same tables.

    def agent(obs, info):          # obs as Env gives it; return an action, or ("Done", box)
        return "MoveAhead"
    cogddn.score(client, agent, "episodes.json", "results/my_agent", label="My VLM agent")

The episodes run one after another as runs of the server (house, start pose, goals and step
limit from the file). The summary comes from `cogddn report merge` (the program's own
aggregation), so give `cogddn=` the program's path when it is not on PATH.
"""
import json
import os
import subprocess

from .env import Env


def _result_line(episode, status, modality):
    metrics = status["metrics"]
    success = bool(metrics["nsr"])
    failure = "" if success else ("wrong Done" if status["called_done"] else "timed out")
    shortest = status.get("shortest_length_m")
    return {"index": episode["index"], "id": episode["id"], "cell": episode["cell"],
            "round": episode.get("round", 1), "outcome": "success" if success else "failure",
            "steps": status["steps"], "path_length_m": status["path_length_m"],
            "shortest_length_m": -1.0 if shortest is None else shortest,
            "nearest_goal_m": status.get("nearest_goal_m"),
            "called_done": status["called_done"], "nsr": success,
            "ssr": bool(metrics["ssr"]), "spl": metrics["spl"], "failure": failure,
            "ever_matched": False, "kb_written": 0, "modality": modality, "memory": "agent's own",
            "episode": episode}


def score(client, agent, episodes_file, out_dir, label="Python agent", modality="RGB",
          depth=False, cogddn="cogddn", progress=None):
    """Runs agent(obs, info) over every episode; returns the summary (summary.json's JSON)."""
    with open(episodes_file) as f:
        episodes = json.load(f)
    run_dir = os.path.join(out_dir, "episodes_run")
    os.makedirs(run_dir, exist_ok=True)
    lines = []
    for k, e in enumerate(episodes["episodes"]):
        env = Env(client, e["demand"], house={"ref": e["house"]}, goals=e["goal_categories"],
                  start=e["start"], max_steps=e["max_steps"], depth=depth)
        # The API takes seeds up to 2^53 (JSON numbers); a Python agent does not use it anyway.
        obs, info = env.reset(seed=int(e["seed"], 16) & (2**53 - 1))
        status = client.get_run(env.run_id)
        while status["state"] != "finished":
            decision = agent(obs, info)
            action, box = (decision if isinstance(decision, tuple) else (decision, None))
            obs, reward, terminated, truncated, info = env.step(action, box=box)
            status = client.get_run(env.run_id)
        lines.append(_result_line(e, status, modality))
        env.close()
        if progress:
            progress(k + 1, len(episodes["episodes"]))
    with open(os.path.join(run_dir, "results.jsonl"), "w") as f:
        for line in lines:
            f.write(json.dumps(line, sort_keys=True) + "\n")
    with open(os.path.join(run_dir, "episodes.json"), "w") as f:
        json.dump(episodes, f)
    config = {"episodes_file": os.path.abspath(episodes_file), "label": label}
    with open(os.path.join(run_dir, "eval.json"), "w") as f:
        json.dump({"config": config}, f)
    subprocess.run([cogddn, "report", "merge", os.path.join(run_dir, "results.jsonl"), "-o",
                    out_dir], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)
