"""Answers every observe with the line given as its argument, as it stands:
the tests' way to send one malformed answer after another without a program each."""
import json
import sys

sys.stdout.write(json.dumps({"type": "hello", "protocol": 1, "name": "answers", "version": "1"}) + "\n")
sys.stdout.flush()
for line in sys.stdin:
    if json.loads(line)["type"] == "observe":
        sys.stdout.write(sys.argv[1] + "\n")
        sys.stdout.flush()
