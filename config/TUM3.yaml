%YAML:1.0
# The camera of the freiburg3 sequences (rgbd_dataset_freiburg3_*) of the TUM RGB-D
# benchmark (Sturm et al., IROS 2012): its published calibration. The fr3 images are
# already undistorted, hence zero distortion.
# ORB-SLAM-style keys, read by eslam::load_camera_settings (sw/camera/camera.h)
# with cv::FileStorage.

Camera.name: "freiburg3"

# Pinhole intrinsics in pixels, for 640x480 images.
Camera.fx: 535.4
Camera.fy: 539.2
Camera.cx: 320.1
Camera.cy: 247.6

# OpenCV radial-tangential distortion of the raw images.
Camera.k1: 0.0
Camera.k2: 0.0
Camera.p1: 0.0
Camera.p2: 0.0
Camera.k3: 0.0

Camera.width: 640
Camera.height: 480

# Depth PNG value per metre.
DepthMapFactor: 5000.0
