"""The VLM router against a real HTTP server on loopback that speaks OpenAI chat completions."""

from __future__ import annotations

import base64
import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from semkin.semantics.strict import strict_issues
from semkin.semantics.vlm import VLMConfig, VLMRouter, VLMRouterError, mark_at
from tests.semantics.scenes import demo_scene

SCENE = demo_scene()
GOOD = json.dumps({"reasoning": "the red button is mark 1", "status": "ok", "reason": "",
                   "steps": [{"primitive": "home"}, {"primitive": "button_press", "press": 1}]})


class ChatServer:
    """Scripted chat-completions server: each request takes the next action of ``script``.

    Actions: ("answer", text), ("status", code), ("sleep", seconds) (answers late; the client times out).
    The last action repeats once the script runs out.
    """

    def __init__(self, script, ollama: bool = False):
        self.script = list(script)
        self.requests: list[dict] = []
        self.ollama = ollama
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *a):  # keep test output quiet
                pass

            def do_POST(self):
                n = int(self.headers.get("Content-Length", 0))
                body = json.loads(self.rfile.read(n))
                server.requests.append({"path": self.path, "headers": dict(self.headers), "body": body})
                want = "/api/chat" if server.ollama else "/v1/chat/completions"
                if self.path != want:
                    return self._send(404, {"error": {"message": f"no route {self.path}"}})
                if "model" not in body or not isinstance(body.get("messages"), list):
                    return self._send(400, {"error": {"message": "model and messages are required"}})
                action = server.script.pop(0) if len(server.script) > 1 else server.script[0]
                kind = action[0]
                if kind == "sleep":
                    time.sleep(action[1])
                    return self._answer(GOOD)
                if kind == "status":
                    return self._send(action[1], {"error": {"message": f"scripted {action[1]}"}})
                return self._answer(action[1])

            def _answer(self, text):
                if server.ollama:
                    return self._send(200, {"model": "m", "message": {"role": "assistant", "content": text}, "done": True})
                return self._send(200, {"id": "chatcmpl-1", "object": "chat.completion", "created": 0, "model": "m",
                                        "choices": [{"index": 0, "finish_reason": "stop",
                                                     "message": {"role": "assistant", "content": text}}],
                                        "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2}})

            def _send(self, code, obj):
                data = json.dumps(obj).encode()
                try:
                    self.send_response(code)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    @property
    def url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}" + ("" if self.ollama else "/v1")

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.httpd.shutdown()
        self.httpd.server_close()


def router(url, **kw) -> VLMRouter:
    cfg = dict(base_url=url, model="test-vlm", connect_timeout_s=1.0, read_timeout_s=0.5, deadline_s=10.0,
               backoff_s=0.01, backoff_max_s=0.05, max_retries=2, max_reasks=2)
    cfg.update(kw)
    return VLMRouter(VLMConfig(**cfg))


@pytest.mark.flaky(reruns=2)  # a 0.5 s read timeout: under heavy load the router retries (two requests)
def test_sends_image_schema_and_facts():
    with ChatServer([("answer", GOOD)]) as srv:
        inst = router(srv.url).route("press the red button", SCENE)
    assert [s.primitive for s in inst.steps] == ["home", "button_press"]
    (req,) = srv.requests
    body = req["body"]
    assert body["model"] == "test-vlm" and body["temperature"] == 0.0
    system, user = body["messages"]
    assert "pick_and_place [pick_frame: mark of a box | cylinder | sphere | rod | peg" in system["content"]
    text, image = user["content"]
    assert "Command: press the red button" in text["text"] and "| 1 | button | red |" in text["text"]
    url = image["image_url"]["url"]
    assert url.startswith("data:image/png;base64,")
    assert base64.b64decode(url.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    rf = body["response_format"]
    assert rf["type"] == "json_schema" and rf["json_schema"]["strict"] is True
    assert strict_issues(rf["json_schema"]["schema"]) == []  # what OpenAI's strict mode accepts
    steps = {s["title"]: s for s in rf["json_schema"]["schema"]["properties"]["steps"]["items"]["anyOf"]}
    assert steps["button_press"]["properties"]["press"]["enum"] == [1]


def test_malformed_output_is_reasked_with_the_error():
    bad = json.dumps({"status": "ok", "reason": "", "reasoning": "", "steps": [{"primitive": "button_press", "press": 99}]})
    with ChatServer([("answer", "I think you should press it."), ("answer", bad), ("answer", f"```json\n{GOOD}\n```")]) as srv:
        r = router(srv.url)
        inst = r.route("press the red button", SCENE)
    assert inst.steps[1]["press"] == 1
    assert len(srv.requests) == 3
    second = srv.requests[1]["body"]["messages"]
    assert second[-2] == {"role": "assistant", "content": "I think you should press it."}
    assert "no JSON or YAML mapping" in second[-1]["content"]
    third = srv.requests[2]["body"]["messages"]
    assert "mark 99 is not in the scene; valid: 1 (red button)" in third[-1]["content"]
    assert [a.kind for a in r.last_attempts] == ["invalid", "invalid", "ok"]


def test_yaml_answer_in_fence_is_accepted():
    yaml_text = "```yaml\nreasoning: button is 1\nstatus: ok\nreason: ''\nsteps:\n  - {primitive: button_press, press: 1}\n```"
    with ChatServer([("answer", yaml_text)]) as srv:
        assert router(srv.url).route("press it", SCENE).steps[0]["press"] == 1


def test_500_and_timeout_are_retried():
    with ChatServer([("status", 500), ("sleep", 1.5), ("answer", GOOD)]) as srv:
        r = router(srv.url)
        t0 = time.monotonic()
        inst = r.route("press the red button", SCENE)
    assert inst.status == "ok"
    assert [a.kind for a in r.last_attempts] == ["http", "timeout", "ok"]
    assert r.last_attempts[0].status_code == 500
    assert time.monotonic() - t0 < 5


def test_persistent_failure_raises_with_every_attempt():
    with ChatServer([("status", 503)]) as srv:
        r = router(srv.url, max_retries=3)
        t0 = time.monotonic()
        with pytest.raises(VLMRouterError) as e:
            r.route("press the red button", SCENE)
    assert time.monotonic() - t0 < 3
    assert len(srv.requests) == 4 and len(e.value.attempts) == 4
    assert all(a.status_code == 503 for a in e.value.attempts)
    assert "scripted 503" in str(e.value) and "no answer after 4 tries" in str(e.value)


def test_persistent_invalid_output_raises_with_raw_outputs():
    with ChatServer([("answer", '{"status": "ok", "steps": [{"primitive": "fly"}]}')]) as srv:
        with pytest.raises(VLMRouterError) as e:
            router(srv.url, max_reasks=1).route("fly", SCENE)
    assert len(srv.requests) == 2
    assert [a.kind for a in e.value.attempts] == ["invalid", "invalid"]
    assert all('"primitive": "fly"' in a.raw for a in e.value.attempts)
    assert "unknown primitive 'fly'" in str(e.value)


def test_client_errors_are_not_retried():
    with ChatServer([("status", 401)]) as srv:
        with pytest.raises(VLMRouterError, match="HTTP 401 \\(not retried\\)"):
            router(srv.url).route("press the red button", SCENE)
    assert len(srv.requests) == 1


def test_deadline_bounds_the_whole_call():
    with ChatServer([("sleep", 3.0)]) as srv:
        t0 = time.monotonic()
        with pytest.raises(VLMRouterError):
            router(srv.url, read_timeout_s=2.0, deadline_s=0.8, max_retries=5).route("press", SCENE)
    assert time.monotonic() - t0 < 2.0


def test_connection_refused_is_retried_then_raises():
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    with pytest.raises(VLMRouterError) as e:
        router(f"http://127.0.0.1:{port}/v1", max_retries=1).route("press", SCENE)
    assert [a.kind for a in e.value.attempts] == ["transport", "transport"]


def test_api_key_from_environment(monkeypatch):
    monkeypatch.setenv("MY_VLM_KEY", "sekrit")
    with ChatServer([("answer", GOOD)]) as srv:
        router(srv.url, api_key_env="MY_VLM_KEY").route("press the red button", SCENE)
    assert srv.requests[0]["headers"]["Authorization"] == "Bearer sekrit"


def test_ollama_native_api_uses_format():
    with ChatServer([("answer", GOOD)], ollama=True) as srv:
        inst = router(srv.url, api="ollama").route("press the red button", SCENE)
    assert inst.status == "ok"
    body = srv.requests[0]["body"]
    assert srv.requests[0]["path"] == "/api/chat" and body["stream"] is False
    assert body["format"]["title"] == "TaskInstance"
    user = body["messages"][1]
    assert isinstance(user["content"], str) and base64.b64decode(user["images"][0])[:4] == b"\x89PNG"


def test_no_marks_mode_maps_points_to_marks():
    pen, plate = SCENE.mark(2), SCENE.mark(3)
    hole = next(m for m in SCENE.marks if m.shape == "hole" and m.index == (1, 1))
    peg = next(m for m in SCENE.marks if m.shape == "peg")
    answer = json.dumps({"reasoning": "", "status": "ok", "reason": "", "steps": [
        {"primitive": "pick_and_place", "pick_frame": list(pen.label_xy), "place_frame": list(plate.label_xy)},
        {"primitive": "pick_and_place", "pick_frame": {"x": peg.label_xy[0], "y": peg.label_xy[1]},
         "place_frame": list(hole.label_xy)}]})
    off_table = json.dumps({"reasoning": "", "status": "ok", "reason": "", "steps": [
        {"primitive": "pick_and_place", "pick_frame": [2, 2], "place_frame": list(plate.label_xy)}]})
    with ChatServer([("answer", off_table), ("answer", answer)]) as srv:
        inst = router(srv.url, marks=False).route("put the pen on the plate and a peg in hole 1,1", SCENE)
    assert [(s["pick_frame"], s["place_frame"]) for s in inst.steps] == [(2, 3), (peg.id, hole.id)]
    first = srv.requests[0]["body"]
    sent = base64.b64decode(first["messages"][1]["content"][1]["image_url"]["url"].split(",", 1)[1])
    import cv2
    import numpy as np

    img = cv2.cvtColor(cv2.imdecode(np.frombuffer(sent, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    assert np.array_equal(img, SCENE.observation.rgb)  # the plain image, not the SoM one
    slot = first["response_format"]["json_schema"]["schema"]["properties"]["steps"]["items"]["anyOf"]
    assert any(s["properties"].get("pick_frame", {}).get("type") == "array" for s in slot)
    assert "point [2.0, 2.0] is on no object" in srv.requests[1]["body"]["messages"][-1]["content"]


def test_mark_at_prefers_the_hole_over_its_board():
    hole = next(m for m in SCENE.marks if m.shape == "hole" and not m.filled)
    assert mark_at(SCENE, hole.label_xy).id == hole.id
    assert mark_at(SCENE, (hole.label_xy[0], hole.label_xy[1]), ids=[4]).id == 4


def test_letter_labels_are_mapped_to_mark_ids():
    import dataclasses

    lettered = dataclasses.replace(SCENE, label_style="letters")
    answer = json.dumps({"reasoning": "", "status": "ok", "reason": "",
                         "steps": [{"primitive": "pick_and_place", "pick_frame": "B", "place_frame": "c"}]})
    with ChatServer([("answer", answer)]) as srv:
        inst = router(srv.url).route("put the pen on the plate", lettered)
    assert inst.steps[0].slots == {"pick_frame": 2, "place_frame": 3}
    assert "A = mark 1, B = mark 2" in srv.requests[0]["body"]["messages"][1]["content"][0]["text"]


def test_make_router_names_bad_options():
    from semkin.core.errors import ConfigError
    from semkin.semantics import make_router

    with pytest.raises(ConfigError, match="unknown router 'gpt'; routers: 'rules', 'openai'"):
        make_router("gpt")
    with pytest.raises(ConfigError, match="bogus: Extra inputs are not permitted; options: .*'base_url'"):
        make_router("openai", bogus=1)
    assert make_router("openai", base_url="http://127.0.0.1:9/v1").config.base_url.endswith(":9/v1")


def test_prompt_file_is_user_editable(tmp_path):
    from semkin.core.errors import ConfigError
    from semkin.semantics.prompts import load_prompt

    p = tmp_path / "mine.txt"
    p.write_text("Be brief. Primitives:\n$library\n=== user ===\n$facts\nDo: $command\n")
    with ChatServer([("answer", GOOD)]) as srv:
        router(srv.url, prompt=str(p)).route("press the red button", SCENE)
    system, user = srv.requests[0]["body"]["messages"]
    assert system["content"].startswith("Be brief.") and "- home [no slots]" in system["content"]
    assert "Do: press the red button" in user["content"][0]["text"]
    p.write_text("$nonsense\n=== user ===\n$command\n")
    with pytest.raises(ConfigError, match=r"unknown placeholder \$nonsense"):
        load_prompt(p).render(command="x")
    with pytest.raises(ConfigError, match="shipped prompts: 'grounding', 'grounding_points'"):
        load_prompt("nope")
