%YAML:1.0
Camera.fx: 500
Camera.fy: 500
Camera.cx: 320
Camera.cy: 240
Camera.k1: 0
Camera.k2: 0
Camera.p1: 0
Camera.p2: 0
DepthMapFactor: 1000
