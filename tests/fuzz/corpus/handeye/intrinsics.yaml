width: 640
height: 480
fx: 525
fy: 525
cx: 319.5
cy: 239.5
distortion: [0.1, -0.2, 0, 0, 0.05]
