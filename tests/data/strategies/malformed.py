"""Misbehaves: answers an observe with a line that is not JSON (cut short)."""
import json
import sys

sys.stdout.write(json.dumps({"type": "hello", "protocol": 1, "name": "malformed", "version": "1"}) + "\n")
sys.stdout.flush()
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        sys.stdout.write('{"type": "propose", "grasps": [{"position": [0.5, 0, 0.2\n')
        sys.stdout.flush()
