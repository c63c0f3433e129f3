"""Arm planning and execution for the Connect Four robot (Drake).

model: robot-only planning plant with the scene's obstacle shapes;
scene_frames: slots, pick frame, chip size read from the station's plant;
ik: suction-tip IK and the cached per-column poses; trajectory: timed joint
moves and their sampled checks; planner: both, per column; execute: running
a plan on the station's PD-actuated Baxter; localise: the board's pose from
the robot camera; check: the `c4drake check trajectories` routine.
"""
