"""Misbehaves: answers an observe with a million grasps on one line (about 100 MB)."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "million", "version": "1"})
grasp = json.dumps({"position": [0.5, 0, 0.2], "rotation": [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
                    "grasp_type": "closing", "opening": 0.05})
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        sys.stdout.write('{"type": "propose", "grasps": [' + ",".join([grasp] * 1000000) + "]}\n")
        sys.stdout.flush()
