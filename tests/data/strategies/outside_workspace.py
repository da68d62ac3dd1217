"""Proposes a grasp 3 m in front of the robot, far outside its workspace, then a good one:
the first alone is invalid, the answer is used."""
import json
import sys


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


send({"type": "hello", "protocol": 1, "name": "outside_workspace", "version": "1"})
down = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        send({"type": "propose", "grasps": [
            {"position": [3.0, 0, 0.2], "rotation": down, "grasp_type": "closing", "opening": 0.05},
            {"position": [0.5, 0, 0.2], "rotation": down, "grasp_type": "closing", "opening": 0.05}]})
