%YAML:1.0
---
Camera.fx: [1, 2]
Camera.fy: { a: 1 }
Camera.cx: "320"
