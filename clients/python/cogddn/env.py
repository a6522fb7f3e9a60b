"""A Gymnasium-style environment over one run of the CogDDN Studio server, so that an agent
written in Python (a VLM pipeline, say) drives the simulator:

    env = cogddn.Env(client, demand="I am thirsty")
    obs, info = env.reset(seed=3)
    obs, reward, terminated, truncated, info = env.step("MoveAhead")

Observations: {"rgb": Frame} (and "depth" with depth=True); Frame.data is raw bytes with
Frame.shape, Frame.array() a numpy array when numpy is installed. Actions: the names in
Env.ACTIONS, or their index; Done takes the selected box: env.step("Done", box=[x0, y0, x1, y1]).

reward is 1.0 on the step that ends the episode successfully (NSR: the agent called Done
within reach of a goal object it can see) and 0.0 otherwise. terminated: the agent called
Done; truncated: the step limit ended the episode. info holds the action's result
(action_success, action_message), the pose, the step, and once the episode is over its
nsr, ssr and spl.
"""
try:  # subclass gymnasium.Env when it is installed (Debian 12 does not ship it)
    import gymnasium as _gym
    _Base = _gym.Env
except ImportError:  # pragma: no cover - depends on the machine
    _Base = object


class Env(_Base):
    ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "Done")

    def __init__(self, client, demand, house=None, goals=None, start=None, max_steps=None,
                 config=None, depth=False):
        self.client = client
        self.demand = demand
        self.house = house
        self.goals = goals
        self.max_steps = max_steps
        self.config = config
        self.depth = depth
        self.run_id = None
        self.start = start  # {"x", "z", "yaw_deg", "horizon_deg"}; None: the house's own
        self._step = 0

    def _observe(self, n):
        obs = {"rgb": self.client.frame(self.run_id, n, "rgb")}
        if self.depth:
            obs["depth"] = self.client.frame(self.run_id, n, "depth")
        return obs

    def reset(self, seed=None, options=None):
        """A new episode: a new run in `house` (or the generated house gen:<seed>)."""
        self.close()
        house = self.house if self.house is not None else {"seed": seed or 0}
        created = self.client.create_run(self.demand, house=house, seed=seed, goals=self.goals,
                                         start=self.start, max_steps=self.max_steps,
                                         config=self.config)
        self.run_id = created["id"]
        status = self.client.get_run(self.run_id)
        self._step = status["steps"]
        return self._observe(self._step), {"run": self.run_id, "step": self._step,
                                            "pose": status["pose"], "episode": status["episode"]}

    def step(self, action, box=None):
        if self.run_id is None:
            raise RuntimeError("call reset() before step()")
        if isinstance(action, int):
            action = self.ACTIONS[action]
        answer = self.client.step(self.run_id, action, box=box)
        status = answer["status"]
        record = answer["records"][0] if answer.get("records") else {}
        self._step = status["steps"]
        over = status["state"] == "finished"
        terminated = over and status["called_done"]
        truncated = over and not status["called_done"]
        metrics = status["metrics"]
        reward = 1.0 if terminated and metrics["nsr"] else 0.0
        info = {"run": self.run_id, "step": self._step, "pose": status["pose"],
                "action_success": record.get("action_success"),
                "action_message": record.get("action_message", "")}
        if over:
            info.update({"nsr": bool(metrics["nsr"]), "ssr": bool(metrics["ssr"]),
                         "spl": metrics["spl"], "path_length_m": status["path_length_m"]})
        return self._observe(self._step), reward, terminated, truncated, info

    def close(self):
        if self.run_id is not None:
            try:
                self.client.delete_run(self.run_id)
            finally:
                self.run_id = None
