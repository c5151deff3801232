%YAML:1.0
# The camera of the freiburg1 sequences (rgbd_dataset_freiburg1_*) of the TUM RGB-D
# benchmark (Sturm et al., IROS 2012): its published calibration.
# ORB-SLAM-style keys, read by eslam::load_camera_settings (sw/camera/camera.h)
# with cv::FileStorage.

Camera.name: "freiburg1"

# Pinhole intrinsics in pixels, for 640x480 images.
Camera.fx: 517.306408
Camera.fy: 516.469215
Camera.cx: 318.643040
Camera.cy: 255.313989

# OpenCV radial-tangential distortion of the raw images.
Camera.k1: 0.262383
Camera.k2: -0.953104
Camera.p1: -0.005358
Camera.p2: 0.002628
Camera.k3: 1.163314

# Rolling shutter: seconds from the first row's exposure to the last's (0 or
# absent: a global shutter). Not part of TUM's calibration: estimated on
# fr1/rpy (docs/accuracy.md), as the freiburg1 preset has it.
Camera.readout_s: 0.017

Camera.width: 640
Camera.height: 480

# Depth PNG value per metre.
DepthMapFactor: 5000.0
