# The authors' 2.65 kg drone (schema: docs/power-model.md).
name: quad2650g
description: >-
  A 2.65 kg multirotor whose steady powers are published in the authors' public code (SAFiRLab/ARENA,
  linedrone_problem_params.yaml, commented block "John's drone": pitch 482 W, roll 482 W, ascent 578 W,
  descent 288 W, mass 2.65 kg). The speed of those flights is not stated; 2 m/s (the paper's protocol) is
  assumed. The same file lists max_speed 36.1 m/s and max_acceleration 60 m/s^2 for it, which describe the
  airframe, not the conditions of the power figures: the quadric ignores speed, so planning far from the
  measured cruise would extrapolate it. v_max and a_max are therefore the paper's defaults, 2.0 m/s and
  2.2 m/s^2.
mass_kg: 2.65
max_speed: 2.0          # v_max, m/s (paper default; airframe limit 36.1 m/s per the authors' file)
max_acceleration: 2.2   # a_max, m/s^2 (paper default; 60 m/s^2 per the authors' file)
cruise_speed: 2.0       # assumed (paper protocol)
axis_powers: {positive_x: 482, negative_x: 482, positive_y: 482, negative_y: 482, ascent: 578, descent: 288}
