%YAML:1.0
Camera.name: "hand-written"
Camera.fx: 517.3
Camera.fy: 516.5
Camera.cx: 318.6
Camera.cy: 255.3
Camera.k1: 0.26
Camera.k2: -0.95
Camera.p1: -0.005
Camera.p2: 0.002
Camera.k3: 1.16
Camera.width: 640
Camera.height: 480
DepthMapFactor: 5000.0
