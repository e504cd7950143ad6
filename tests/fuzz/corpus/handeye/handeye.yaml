# seamline calibration v1 (hand-eye, eye-in-hand): flange = rotation * camera + translation (metres)
kind: eye_in_hand
method: refined
start: daniilidis  # the closed form it started from
rotation:
  - [0.04077759114, -0.9939970078, 0.1015240687]
  - [0.9967382461, 0.03338573511, -0.0734728618]
  - [0.06964234912, 0.1041889685, 0.9921162241]
quaternion: [0.7187279649, 0.0617973138, 0.01108963376, 0.6924508823]  # w x y z
axis_angle: {axis: [0.08887973442, 0.01594962051, 0.9959146562], angle_deg: 88.10088303}
translation: [0.03495661558, -0.05988848444, 0.1052223433]
scale: 1
