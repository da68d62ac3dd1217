# The strategies of docs/results.md's comparison on the thesis's five complex
# scenes (issue 24): the source's reflex and random baseline, the oracle
# (the evaluator's upper bound, an oracle mode) and the example strategy that
# sees only the stereo pair (examples/strategies/top_down_stereo.py, run with
# Debian's python3, which has python3-numpy and python3-opencv).
#
#   build/oacbench compare scenarios/grasp_reflex/complex/complex_scene_?.yaml \
#       --strategies-file examples/compare/complex_scenes.yaml --trials 5 --out results/strategies
strategies:
  - label: reflex
    strategy: reflex
  - label: random
    strategy: random
  - label: oracle
    strategy: oracle
  - label: stereo_top_down
    strategy: {external: [/usr/bin/python3, ../strategies/top_down_stereo.py]}
