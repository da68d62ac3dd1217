"""For the end-to-end test: one grasp from above in cycle 0 of each trial and
nothing after it, except in trial 1, where it answers a line that is not JSON.
It logs every message type it gets to stderr (the run's strategy_stderr/)."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message, allow_nan=False) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "misbehaves_in_trial_1", "version": "0.3"})
print("started", file=sys.stderr, flush=True)
trial = None
for line in sys.stdin:
    message = json.loads(line)
    kind = message["type"]
    print(f"trial {message.get('trial')}: {kind}" + (f" {message['outcome']}" if kind == "outcome" else ""),
          file=sys.stderr, flush=True)
    if kind == "begin_trial":
        trial = message["trial"]
    elif kind == "observe":
        if trial == 1:
            sys.stdout.write("this is not JSON\n")
            sys.stdout.flush()
        elif message["cycle"] == 0 and message["batch"] == 0:
            send({"type": "propose", "grasps": [
                {"position": [0.45, 0.0, -0.15], "rotation": [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
                 "grasp_type": "closing", "opening": 0.06, "label": "from_above", "score": 1.0}]})
        else:
            send({"type": "propose", "grasps": []})
