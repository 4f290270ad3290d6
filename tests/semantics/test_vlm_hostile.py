"""Issue 14: a misbehaving VLM server on loopback (real HTTP): secrets, huge and hostile answers."""

from __future__ import annotations

import json
import logging
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from semkin.semantics.vlm import VLMConfig, VLMRouter, VLMRouterError
from tests.semantics.scenes import demo_scene

SCENE = demo_scene()
KEY = "sk-test-0123456789abcdef"
GOOD = json.dumps({"reasoning": "", "status": "ok", "reason": "", "steps": [{"primitive": "home"}]})


def _chat(text: str) -> dict:
    return {"choices": [{"index": 0, "message": {"role": "assistant", "content": text}}]}


class Server:
    """Each request gets the next reply of ``script``: a function (headers) -> (status, JSON body)."""

    def __init__(self, script):
        self.script = list(script)
        self.requests: list[dict] = []
        srv = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *a):
                pass

            def do_POST(self):
                body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))))
                srv.requests.append({"headers": dict(self.headers), "body": body})
                reply = srv.script.pop(0) if len(srv.script) > 1 else srv.script[0]
                code, obj = reply(dict(self.headers))
                data = json.dumps(obj).encode()
                self.send_response(code)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.02}, daemon=True)

    @property
    def url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}/v1"

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.httpd.shutdown()
        self.httpd.server_close()


def echo_key(code: int):
    return lambda h: (code, {"error": {"message": f"invalid credentials: {h.get('Authorization')}"}})


def answer(text: str):
    return lambda h: (200, _chat(text))


def _router(url: str, **kw) -> VLMRouter:
    cfg = dict(base_url=url, model="m", api_key_env="MY_VLM_KEY", read_timeout_s=2.0, deadline_s=10.0,
               backoff_s=0.01, backoff_max_s=0.02, max_retries=1, max_reasks=1)
    cfg.update(kw)
    return VLMRouter(VLMConfig(**cfg))


@pytest.mark.parametrize("code", [401, 500])
def test_api_key_echoed_in_an_error_body_is_redacted(monkeypatch, caplog, code):
    monkeypatch.setenv("MY_VLM_KEY", KEY)
    caplog.set_level(logging.DEBUG)
    with Server([echo_key(code)]) as srv:
        r = _router(srv.url)
        with pytest.raises(VLMRouterError) as e:
            r.route("press the red button", SCENE)
    assert srv.requests[0]["headers"]["Authorization"] == f"Bearer {KEY}"  # the key was sent ...
    text = str(e.value) + repr(e.value.attempts) + repr(r.last_attempts) + caplog.text
    assert "invalid credentials: Bearer [REDACTED]" in str(e.value)
    assert KEY not in text  # ... and is nowhere in what is written or printed


def test_api_key_repeated_by_the_model_is_redacted(monkeypatch):
    monkeypatch.setenv("MY_VLM_KEY", KEY)
    with Server([answer(f"my key is {KEY}"), answer(json.dumps({"status": f"{KEY}", "steps": []}))]) as srv:
        with pytest.raises(VLMRouterError) as e:
            _router(srv.url).route("press the red button", SCENE)
    assert KEY not in str(e.value) and KEY not in repr(e.value.attempts)
    ok = json.dumps({"status": "ok", "reason": "", "reasoning": f"the key is {KEY}", "steps": [{"primitive": "home"}]})
    with Server([answer(ok)]) as srv:
        r = _router(srv.url)
        inst = r.route("go home", SCENE)
    assert inst.reasoning == "the key is [REDACTED]" and KEY not in repr(r.last_attempts)


def test_huge_answer_is_refused_and_the_reask_sends_a_cut_copy():
    huge = json.dumps({"status": "ok", "reasoning": "x" * 5_000_000, "steps": [{"primitive": "home"}]})
    with Server([answer(huge), answer(GOOD)]) as srv:
        inst = _router(srv.url).route("go home", SCENE)
    assert inst.steps[0].primitive == "home"
    resent = srv.requests[1]["body"]["messages"]
    assert len(resent[-2]["content"]) < 2_100 and "more characters cut" in resent[-2]["content"]
    assert "more than the limit of 65536 bytes" in resent[-1]["content"]


def test_alias_bomb_answer_is_refused_fast_and_reasked():
    levels = ['a0: &a0 ["x","x","x","x","x","x","x","x","x","x"]']
    for i in range(1, 9):
        levels.append(f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 10) + "]")
    bomb = "status: ok\nsteps: [{primitive: home}]\n" + "\n".join(levels)
    with Server([answer(bomb), answer(GOOD)]) as srv:
        r = _router(srv.url, deadline_s=5.0)  # the bomb used to run past any deadline
        r.route("go home", SCENE)
    assert [a.kind for a in r.last_attempts] == ["invalid", "ok"] and "aliases" in r.last_attempts[0].error


def test_odd_values_from_the_model_are_reasked_not_raised():
    bad = json.dumps({"status": "ok", "steps": [{"primitive": ["home"]}, {"primitive": "button_press", "press": "²"},
                                                {"primitive": "push", "object": 2, "direction": "left",
                                                 "distance": 10 ** 400}]})
    with Server([answer(bad), answer(GOOD)]) as srv:
        r = _router(srv.url)
        r.route("go home", SCENE)
    err = r.last_attempts[0].error
    assert "unknown primitive ['home']" in err and "not a mark id" in err and "not a finite number" in err
