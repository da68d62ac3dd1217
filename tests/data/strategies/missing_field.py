"""Misbehaves: the fourth grasp of its answer (grasp 3) has no position."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "missing_field", "version": "1"})
down = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        grasps = [{"position": [0.5, 0.01 * k, 0.2], "rotation": down, "grasp_type": "closing", "opening": 0.05}
                  for k in range(4)]
        del grasps[3]["position"]
        send({"type": "propose", "grasps": grasps})
