"""Misbehaves: says hello, then never reads its stdin, so the harness's messages fill the pipe."""
import json
import sys
import time

sys.stdout.write(json.dumps({"type": "hello", "protocol": 1, "name": "deaf", "version": "1"}) + "\n")
sys.stdout.flush()
time.sleep(3600)
