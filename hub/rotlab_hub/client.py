"""A simulated hub user, for the tests (tests/test_hub.py) and the load benchmark (benchmarks/bench_hub.py).

It does what a learner's browser does, through the same doors: logs in with the Unix password
(``POST /hub/api/users/NAME/tokens`` with the credentials, PAM behind it), starts the server,
reads and writes files with the contents API, runs code in a kernel over its websocket (the
Jupyter messaging protocol, JSON frames), and fetches / submits through nbgrader's assignment
list (the JupyterLab "Assignments" panel calls the same endpoints). Needs ``requests`` and
``websocket-client`` (both come with JupyterHub and Jupyter Server).
"""

from __future__ import annotations

import json
import time
import uuid
from datetime import datetime, timezone

import requests
import websocket


class HubError(RuntimeError):
    pass


class User:
    def __init__(self, hub_url: str, name: str, password: str | None = None, token: str | None = None):
        self.hub_url = hub_url.rstrip("/")
        self.name = name
        self.password = password
        self.http = requests.Session()
        self.token = None
        if token:
            self._use_token(token)
        self.timings = []  # (what, seconds) of every hub API request, for the benchmark

    # --- the hub ---------------------------------------------------------------------------------
    def _use_token(self, token):
        self.token = token
        self.http.headers["Authorization"] = f"token {token}"

    def hub(self, method, path, **kw):
        start = time.perf_counter()
        r = self.http.request(method, f"{self.hub_url}/hub/api/{path.lstrip('/')}", timeout=kw.pop("timeout", 60), **kw)
        self.timings.append((path, time.perf_counter() - start))
        return r

    def login(self, password: str | None = None) -> str:
        """A token for this user, given their Unix password (the hub checks it with PAM)."""
        password = password or self.password
        r = requests.post(f"{self.hub_url}/hub/api/users/{self.name}/tokens", timeout=60,
                          json={"auth": {"username": self.name, "password": password}, "note": "rotlab_hub.client",
                                "expires_in": 3600})
        if r.status_code != 201:
            raise HubError(f"{self.name}: login refused ({r.status_code} {r.text[:200]})")
        self._use_token(r.json()["token"])
        return self.token

    def server_ready(self) -> bool:
        r = self.hub("GET", f"users/{self.name}")
        r.raise_for_status()
        server = r.json().get("servers", {}).get("")
        return bool(server and server.get("ready"))

    def spawn(self, timeout: float = 180) -> float:
        """Start this user's server and wait until it answers; returns the seconds it took."""
        start = time.perf_counter()
        r = self.hub("POST", f"users/{self.name}/server", timeout=timeout)
        if r.status_code not in (201, 202, 400):  # 400: already running
            raise HubError(f"{self.name}: spawn failed ({r.status_code} {r.text[:300]})")
        while not self.server_ready():
            if time.perf_counter() - start > timeout:
                raise HubError(f"{self.name}: server not ready after {timeout} s")
            time.sleep(0.5)
        return time.perf_counter() - start

    def stop(self):
        self.hub("DELETE", f"users/{self.name}/server")

    # --- the user's own server ---------------------------------------------------------------------
    def url(self, path="", user=None, ws=False):
        base = f"{self.hub_url}/user/{user or self.name}/{path.lstrip('/')}"
        return base.replace("http", "ws", 1) if ws else base

    def api(self, method, path, user=None, **kw):
        return self.http.request(method, self.url(path, user), timeout=kw.pop("timeout", 120), **kw)

    def read_notebook(self, path: str) -> dict:
        r = self.api("GET", f"api/contents/{path}", params={"content": 1})
        if r.status_code != 200:
            raise HubError(f"{self.name}: cannot read {path} ({r.status_code})")
        return r.json()["content"]

    def write_notebook(self, path: str, nb: dict) -> None:
        r = self.api("PUT", f"api/contents/{path}", json={"type": "notebook", "format": "json", "content": nb})
        if r.status_code not in (200, 201):
            raise HubError(f"{self.name}: cannot save {path} ({r.status_code} {r.text[:200]})")

    def nbgrader(self, action: str, assignment: str, course: str = "rotlab"):
        """fetch / submit / fetch_feedback, as the Assignments panel does."""
        r = self.api("POST", f"assignments/{action}", data={"course_id": course, "assignment_id": assignment},
                     timeout=300)
        if r.status_code != 200:
            raise HubError(f"{self.name}: nbgrader {action} {assignment}: {r.status_code} {r.text[:300]}")
        out = r.json()
        if isinstance(out, dict) and out.get("success") is False:
            raise HubError(f"{self.name}: nbgrader {action} {assignment} failed: {out.get('value')}")
        return out

    def kernel(self) -> "Kernel":
        r = self.api("POST", "api/kernels", json={"name": "python3"})
        if r.status_code != 201:
            raise HubError(f"{self.name}: cannot start a kernel ({r.status_code} {r.text[:200]})")
        return Kernel(self, r.json()["id"])


class Kernel:
    """One kernel of a user's server, driven over its websocket (``/api/kernels/ID/channels``)."""

    def __init__(self, user: User, kernel_id: str):
        self.user, self.id = user, kernel_id
        self.session = uuid.uuid4().hex
        self.ws = self._connect()

    def _connect(self):
        return websocket.create_connection(self.user.url(f"api/kernels/{self.id}/channels", ws=True),
                                           header=[f"Authorization: token {self.user.token}"], timeout=600)

    def _recv(self, deadline: float) -> str | None:
        """The next frame; '' once the server has closed the websocket; None when nothing came for a few seconds
        (the server's pings are answered inside recv and would otherwise keep a dead kernel's wait going)."""
        self.ws.settimeout(max(0.1, min(5.0, deadline - time.monotonic())))
        try:
            return self.ws.recv()
        except websocket.WebSocketTimeoutException:
            return None
        except websocket.WebSocketConnectionClosedException:
            return ""

    def execute(self, code: str, timeout: float = 300) -> dict:
        """Run code; returns {"status", "stdout", "stderr", "error", "outputs"} once the kernel is idle again.

        A kernel left unread for a minute or two was seen to find its websocket closed (presumably the server's
        pings, which this client answers only while it reads; not confirmed). If the websocket closes before
        any answer to the request came, it connects again and sends the request once more."""
        for attempt in (1, 2):
            result = self._execute(code, timeout)
            if result is not None:
                return result
            self.ws = self._connect()
        raise HubError(f"{self.user.name}: the kernel's websocket closed twice before {code[:60]!r} was answered")

    def _execute(self, code: str, timeout: float):
        msg_id = uuid.uuid4().hex
        request = json.dumps({
            "header": {"msg_id": msg_id, "msg_type": "execute_request", "session": self.session,
                       "username": self.user.name, "version": "5.3",
                       "date": datetime.now(timezone.utc).isoformat()},
            "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
            "content": {"code": code, "silent": False, "store_history": True, "user_expressions": {},
                        "allow_stdin": False, "stop_on_error": True}})
        try:
            self.ws.send(request)
        except (websocket.WebSocketConnectionClosedException, BrokenPipeError, ConnectionResetError):
            return None
        result = {"status": None, "stdout": "", "stderr": "", "error": None, "outputs": []}
        idle = answered = False
        deadline = time.monotonic() + timeout
        while not (idle and result["status"]):
            if time.monotonic() > deadline:
                raise TimeoutError(f"{self.user.name}: no answer to {code[:60]!r} within {timeout} s")
            frame = self._recv(deadline)
            if frame is None:
                continue
            if not frame:
                if answered:
                    raise HubError(f"{self.user.name}: the kernel's websocket closed while {code[:60]!r} ran")
                return None
            msg = json.loads(frame)
            if msg["msg_type"] == "status" and msg["content"].get("execution_state") == "dead":
                raise HubError(f"{self.user.name}: the kernel died (running {code[:60]!r})")
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                continue
            answered = True
            kind, content = msg["msg_type"], msg["content"]
            if kind == "stream":
                result[content["name"]] += content["text"]
            elif kind in ("execute_result", "display_data"):
                result["outputs"].append({"output_type": kind, "data": content["data"],
                                          "metadata": content.get("metadata", {}),
                                          **({"execution_count": content.get("execution_count")}
                                             if kind == "execute_result" else {})})
            elif kind == "error":
                result["error"] = f"{content['ename']}: {content['evalue']}"
            elif kind == "status" and content["execution_state"] == "idle":
                idle = True
            elif kind == "execute_reply":
                result["status"] = content["status"]
        return result

    def run_notebook(self, nb: dict, timeout: float = 300) -> list:
        """Run every code cell in order (as Run All does), storing outputs in nb; returns the errors."""
        errors = []
        for cell in nb["cells"]:
            if cell["cell_type"] != "code":
                continue
            source = cell["source"] if isinstance(cell["source"], str) else "".join(cell["source"])
            out = self.execute(source, timeout)
            cell["outputs"] = ([{"output_type": "stream", "name": "stdout", "text": out["stdout"]}] if out["stdout"] else []) \
                + out["outputs"]
            if out["error"]:
                errors.append(out["error"])
        return errors

    def close(self):
        try:
            self.ws.close()
        finally:
            self.user.api("DELETE", f"api/kernels/{self.id}")
