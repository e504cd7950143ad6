color: {width: 640, height: 480, fx: 525, fy: 525, cx: 319.5, cy: 239.5}
