# The LineDrone, the paper's vehicle (schema: docs/power-model.md).
name: linedrone
description: >-
  LineDrone, the 20 kg power-line inspection UAV of Hydro-Quebec and DroneVolt flown in the ARENA paper.
  Steady electrical powers at cruise from the authors' public code (SAFiRLab/ARENA,
  linedrone_problem_params.yaml: pitch 3102 W, roll 3102 W, ascent 3475 W, descent 3080 W; pitch taken as
  the x axis, roll as y), measured in the paper's protocol at 2 m/s. v_max = 2.0 m/s and a_max = 2.2 m/s^2
  are the paper's hyperparameters (Sec. V); the authors' parameter file says a_max was taken from flight logs
  (it sets max_speed 0.5 m/s for its demos).
mass_kg: 20
max_speed: 2.0          # v_max, m/s (paper)
max_acceleration: 2.2   # a_max, m/s^2 (paper)
cruise_speed: 2.0       # speed of the axis flights, m/s (paper: 42 flights at 2 m/s)
axis_powers: {positive_x: 3102, negative_x: 3102, positive_y: 3102, negative_y: 3102, ascent: 3475, descent: 3080}
