"""Misbehaves: answers the first observe of its life, exits with status 5 at the second."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "crash_mid", "version": "1"})
observed = 0
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        observed += 1
        if observed == 2:
            sys.exit(5)
        send({"type": "propose", "grasps": []})
