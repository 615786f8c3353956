# arena vehicle profile (schema: docs/power-model.md)
name: zeng2019_synthetic
description: "Synthetic rotary-wing UAV: the model of Zeng, Xu & Zhang 2019 (IEEE TWC 18(4), Table I, weight 20 N) plus a momentum-theory climb/descent term, flown by 'arena power synth --preset speeds --seed 1 --noise 2' (114 directions on the sphere at 1, 2, 4, ..., 20 m/s and one hover flight). Fitted by `arena power fit` from speeds.csv: quadric at 2.000 m/s by least squares, power residual (114 flights, duration-weighted, Levenberg-Marquardt from the algebraic fit), RMS residual 2.113 W; speed-dependent model from 11 cruise speeds, hover power 168.75 W. max_speed = highest flown speed, max_acceleration = paper default."
mass_kg: 2.039432426
max_speed: 20  # v_max, m/s
max_acceleration: 2.2  # a_max, m/s^2
cruise_speed: 2  # speed of the axis flights, m/s
axis_powers: {positive_x: 163.9252821917497, negative_x: 163.74753613978805, positive_y: 164.3146793588358, negative_y: 164.4487443432769, ascent: 194.14810891843354, descent: 158.77289566184663}  # W
speed_dependent:
  hover_power: 168.75125479747717  # W
  cruise:
    - {speed: 1, axis_powers: {positive_x: 167.33514575853047, negative_x: 169.3126494699107, positive_y: 167.52110329962798, negative_y: 167.4673402367547, ascent: 180.96022202806324, descent: 163.6632307395186}}
    - {speed: 2, axis_powers: {positive_x: 163.9252821917497, negative_x: 163.74753613978805, positive_y: 164.3146793588358, negative_y: 164.4487443432769, ascent: 194.14810891843354, descent: 158.77289566184663}}
    - {speed: 4, axis_powers: {positive_x: 152.7019262732956, negative_x: 154.20131626990494, positive_y: 153.3654223893416, negative_y: 153.41479400285186, ascent: 228.28095219297833, descent: 149.59975468626308}}
    - {speed: 6, axis_powers: {positive_x: 143.81303340665187, negative_x: 144.86860280646835, positive_y: 143.64825265893398, negative_y: 143.1059949186104, ascent: 268.2839347611366, descent: 137.46467871070996}}
    - {speed: 8, axis_powers: {positive_x: 139.11966136533906, negative_x: 139.38162776801826, positive_y: 138.60013278835243, negative_y: 139.5684706267756, ascent: 310.38940398517127, descent: 123.73284580735317}}
    - {speed: 10, axis_powers: {positive_x: 140.77564081122554, negative_x: 139.8037134413901, positive_y: 139.5338871100618, negative_y: 139.46239658825192, ascent: 347.6591594317114, descent: 110.14005474618037}}
    - {speed: 12, axis_powers: {positive_x: 143.33949117337602, negative_x: 143.63392765729213, positive_y: 143.60395467317878, negative_y: 143.2837441821878, ascent: 381.37334599032573, descent: 97.09568306298236}}
    - {speed: 14, axis_powers: {positive_x: 150.59302841460618, negative_x: 151.18929639280455, positive_y: 150.52811919858252, negative_y: 149.4578003493224, ascent: 412.95951939135574, descent: 88.9381520386718}}
    - {speed: 16, axis_powers: {positive_x: 160.7175139602867, negative_x: 161.40960037385008, positive_y: 160.4872338165505, negative_y: 160.58014240656433, ascent: 445.6023244662889, descent: 84.98671342730623}}
    - {speed: 18, axis_powers: {positive_x: 173.23649793759273, negative_x: 173.02826160739215, positive_y: 174.18321527467333, negative_y: 173.956710352481, ascent: 477.00705543890297, descent: 83.45170819013396}}
    - {speed: 20, axis_powers: {positive_x: 190.09488802360778, negative_x: 189.92455928383797, positive_y: 190.18967395021798, negative_y: 190.98595673052617, ascent: 508.9793031477298, descent: 84.82876107867949}}
