"""A client of the CogDDN Studio HTTP/JSON API (docs/http_api.md), standard library only.

Every method is one API operation (its operationId in /v1/openapi.json is in the docstring).
Errors come back as ApiError (status, code, type, message, the whole error body); a knowledge
base write whose revision is stale raises ConflictError carrying the current revision.
"""
import json
import time
import urllib.error
import urllib.parse
import urllib.request


class ApiError(Exception):
    """An error answer of the API: HTTP status, the error's type and message."""

    def __init__(self, status, type_, message, body=None):
        super().__init__("HTTP %d %s: %s" % (status, type_, message))
        self.status = status
        self.type = type_
        self.message = message
        self.body = body or {}


class ConflictError(ApiError):
    """A knowledge-base change on a revision that is no longer current (412)."""

    def __init__(self, status, type_, message, body=None):
        super().__init__(status, type_, message, body)
        self.current_revision = (body or {}).get("error", {}).get("current_revision")


class Frame:
    """A frame's pixels: `data` (bytes, row by row from the top), `shape`, `dtype`
    ("uint8" RGB or "float32" depth in metres). `array()` gives a numpy array when numpy is
    installed."""

    def __init__(self, data, width, height, channels, dtype):
        self.data, self.width, self.height = data, width, height
        self.channels, self.dtype = channels, dtype
        self.shape = (height, width, channels) if channels > 1 else (height, width)

    def array(self):
        import numpy  # optional: only when asked for
        return numpy.frombuffer(self.data, dtype=numpy.dtype(self.dtype).newbyteorder("<")) \
            .reshape(self.shape)


class Client:
    """Client("http://127.0.0.1:8080", token=None, timeout=120)."""

    def __init__(self, base_url, token=None, timeout=120.0):
        self.base_url = base_url.rstrip("/")
        self.token = token
        self.timeout = timeout

    # ---------------------------------------------------------------- transport
    def _request(self, method, path, body=None, headers=None, query=None, raw=False):
        url = self.base_url + path
        if query:
            url += "?" + urllib.parse.urlencode({k: v for k, v in query.items() if v is not None})
        h = {"Accept": "application/json"}
        if self.token:
            h["Authorization"] = "Bearer " + self.token
        h.update(headers or {})
        data = None
        if body is not None:
            data = json.dumps(body).encode("utf-8")
            h["Content-Type"] = "application/json"
        req = urllib.request.Request(url, data=data, method=method, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as res:
                payload = res.read()
                if raw:
                    return payload, res.headers
                return (json.loads(payload) if payload else None), res.headers
        except urllib.error.HTTPError as e:
            payload = e.read()
            try:
                err = json.loads(payload)
            except ValueError:
                err = {"error": {"type": "unknown", "message": payload.decode("utf-8", "replace")}}
            info = err.get("error", {}) if isinstance(err, dict) else {}
            cls = ConflictError if e.code == 412 else ApiError
            raise cls(e.code, info.get("type", ""), info.get("message", str(e)), err) from None
        except urllib.error.URLError as e:
            raise ApiError(0, "unreachable", "%s: %s" % (url, e.reason)) from None

    def _json(self, method, path, body=None, headers=None, query=None):
        return self._request(method, path, body, headers, query)[0]

    # ---------------------------------------------------------------- meta
    def health(self):
        """health"""
        return self._json("GET", "/v1/health")

    def openapi(self):
        """openapi"""
        return self._json("GET", "/v1/openapi.json")

    # ---------------------------------------------------------------- runs
    def create_run(self, demand, house=None, seed=None, goals=None, start=None, max_steps=None,
                   name=None, config=None):
        """createRun. house: {"seed": N}, {"ref": "gen:17"} or {"procthor": {...}}."""
        body = {"demand": demand, "house": house if house is not None else {"seed": 0}}
        for key, value in (("seed", seed), ("goals", goals), ("start", start),
                           ("max_steps", max_steps), ("name", name), ("config", config)):
            if value is not None:
                body[key] = value
        return self._json("POST", "/v1/runs", body)

    def list_runs(self):
        """listRuns"""
        return self._json("GET", "/v1/runs")

    def get_run(self, run_id):
        """getRun"""
        return self._json("GET", "/v1/runs/%s" % run_id)

    def delete_run(self, run_id):
        """deleteRun"""
        self._json("DELETE", "/v1/runs/%s" % run_id)

    def step(self, run_id, action=None, box=None, wait=True):
        """stepRun: a manual action ("MoveAhead"; Done may take box [x0, y0, x1, y1]), or one
        agent decision when action is None."""
        body = {"auto": True} if action is None else {"action": action}
        if box is not None:
            body["box"] = list(box)
        return self._json("POST", "/v1/runs/%s/step" % run_id, body,
                          query=None if wait else {"wait": "false"})

    def run(self, run_id, max_steps=None):
        """runRun: the agent goes on to the end (answers at once)."""
        return self._json("POST", "/v1/runs/%s/run" % run_id,
                          {} if max_steps is None else {"max_steps": max_steps})

    def pause(self, run_id):
        """pauseRun"""
        return self._json("POST", "/v1/runs/%s/pause" % run_id, {})

    def reset(self, run_id):
        """resetRun"""
        return self._json("POST", "/v1/runs/%s/reset" % run_id, {})

    def steps(self, run_id, start=None, stop=None):
        """listSteps: the step records [start, stop) with their chains of thought."""
        return self._json("GET", "/v1/runs/%s/steps" % run_id, query={"from": start, "to": stop})

    def get_step(self, run_id, n):
        """getStep"""
        return self._json("GET", "/v1/runs/%s/steps/%d" % (run_id, n))

    def thought(self, run_id, n):
        """The chain of thought (Description, Reasoning, Decision) of step n (getStep)."""
        return self.get_step(run_id, n).get("thought", {})

    def image(self, run_id, n, kind="rgb"):
        """getRgbPng, getDepthPng, getIdsPng, getDetectionsPng, getTruthPng, getTopdownPng:
        PNG bytes."""
        if kind not in ("rgb", "depth", "ids", "detections", "truth", "topdown"):
            raise ValueError("kind: rgb, depth, ids, detections, truth or topdown, not %r" % kind)
        return self._request("GET", "/v1/runs/%s/steps/%d/%s.png" % (run_id, n, kind),
                             raw=True)[0]

    def truth(self, run_id, n):
        """getTruth: step n's detections against the frame's exact ones (true positives with
        their IoU, false positives, misses)."""
        return self._json("GET", "/v1/runs/%s/steps/%d/truth.json" % (run_id, n))

    def frame(self, run_id, n, kind="rgb"):
        """getRgbRaw, getDepthRaw: the pixels as a Frame (no image decoding)."""
        if kind not in ("rgb", "depth"):
            raise ValueError("kind: rgb or depth, not %r" % kind)
        data, headers = self._request("GET", "/v1/runs/%s/steps/%d/%s.raw" % (run_id, n, kind),
                                      raw=True)
        return Frame(data, int(headers["X-Width"]), int(headers["X-Height"]),
                     int(headers["X-Channels"]), headers["X-Dtype"])

    # ---------------------------------------------------------------- knowledge base
    def list_entries(self, **query):
        """listEntries: q, source, process, category, tag, order, page, limit, after."""
        return self._json("GET", "/v1/kb/entries", query=query)

    def create_entry(self, entry):
        """createEntry"""
        return self._json("POST", "/v1/kb/entries", entry)

    def get_entry(self, entry_id):
        """getEntry (its "revision" is the ETag)"""
        return self._json("GET", "/v1/kb/entries/%d" % entry_id)

    def patch_entry(self, entry_id, patch, revision=None):
        """patchEntry: a JSON merge patch. With revision None the entry's current revision is
        read first; a stale revision raises ConflictError with current_revision."""
        if revision is None:
            revision = self.get_entry(entry_id)["revision"]
        return self._json("PATCH", "/v1/kb/entries/%d" % entry_id, patch,
                          headers={"If-Match": '"%d"' % revision})

    def delete_entry(self, entry_id, revision=None):
        """deleteEntry (If-Match handled as in patch_entry)"""
        if revision is None:
            revision = self.get_entry(entry_id)["revision"]
        self._json("DELETE", "/v1/kb/entries/%d" % entry_id,
                   headers={"If-Match": '"%d"' % revision})

    def nearest_entries(self, situation, k=8):
        """nearestEntries"""
        return self._json("POST", "/v1/kb/nearest", {"situation": situation, "k": k})

    # ---------------------------------------------------------------- evaluations
    def start_eval(self, config):
        """startEval: an evaluation configuration (docs/evaluation.md)."""
        return self._json("POST", "/v1/evals", config)

    def list_evals(self):
        """listEvals"""
        return self._json("GET", "/v1/evals")

    def get_eval(self, eval_id):
        """getEval"""
        return self._json("GET", "/v1/evals/%s" % eval_id)

    def cancel_eval(self, eval_id):
        """cancelEval"""
        return self._json("POST", "/v1/evals/%s/cancel" % eval_id, {})

    def eval_results(self, eval_id):
        """evalResults"""
        return self._json("GET", "/v1/evals/%s/results" % eval_id)

    def wait_eval(self, eval_id, poll_s=1.0, timeout_s=3600, progress=None):
        """Polls getEval until the evaluation is no longer running (progress(status) on each
        poll); returns evalResults."""
        deadline = time.monotonic() + timeout_s
        while True:
            status = self.get_eval(eval_id)
            if progress:
                progress(status)
            if status.get("progress", {}).get("state") != "running":
                return self.eval_results(eval_id)
            if time.monotonic() > deadline:
                raise TimeoutError("evaluation %s still running after %g s" % (eval_id, timeout_s))
            time.sleep(poll_s)
