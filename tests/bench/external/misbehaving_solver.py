#!/usr/bin/env python3
"""A test-only external solver that misbehaves on request (parameter "mode"), to test that the
harness turns each kind of misbehaviour into a failure row and restarts the process. Every answer
carries the process id in diagnostics.pid, so a test can tell a kept process from a new one."""
import json
import os
import sys
import time

for line in sys.stdin:
    request = json.loads(line)
    mode = request["params"]["mode"]
    start = request["scenario"]["start"]["position"]
    goal = request["scenario"]["goal"]["position"]
    answer = {"id": request["id"], "status": "ok", "message": "",
              "segments": [{"type": "line", "start": start, "end": goal}],
              "diagnostics": {"pid": os.getpid(), "mode": mode}}
    if mode == "crash":
        os.kill(os.getpid(), 9)
    elif mode == "exit":
        sys.exit(3)
    elif mode == "hang":
        time.sleep(60)
    elif mode == "garbage":
        sys.stdout.write("this is not JSON\n")
    elif mode == "wrong-id":
        answer["id"] = request["id"] + 1
        sys.stdout.write(json.dumps(answer) + "\n")
    elif mode == "bad-status":
        answer["status"] = "great"
        sys.stdout.write(json.dumps(answer) + "\n")
    elif mode == "not-ok":
        answer["status"] = "not_converged"
        answer["message"] = "gave up after 3 tries"
        answer["summary"] = {"iterations": 3}
        sys.stdout.write(json.dumps(answer) + "\n")
    elif mode == "no-newline":
        sys.stdout.write(json.dumps(answer))
        sys.stdout.flush()
        time.sleep(60)
    else:
        sys.stdout.write(json.dumps(answer) + "\n")
    sys.stdout.flush()
