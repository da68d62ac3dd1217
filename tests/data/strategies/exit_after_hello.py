"""Misbehaves: says hello and exits at once (status 0), so the harness writes to a closed pipe."""
import json
import sys

sys.stdout.write(json.dumps({"type": "hello", "protocol": 1, "name": "exit_after_hello", "version": "1"}) + "\n")
sys.stdout.flush()
