"""Proposes a grasp whose rotation is not orthonormal (scaled by 1.1), then a good one:
the first alone is invalid, the answer is used."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "non_orthonormal", "version": "1"})
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        send({"type": "propose", "grasps": [
            {"position": [0.5, 0, 0.2], "rotation": [[1.1, 0, 0], [0, 1.1, 0], [0, 0, 1.1]],
             "grasp_type": "closing", "opening": 0.05},
            {"position": [0.5, 0, 0.2], "rotation": [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
             "grasp_type": "closing", "opening": 0.05}]})
