# A scenario naming an experiment that does not exist.
experiment: grasp_everything
trials: 1
