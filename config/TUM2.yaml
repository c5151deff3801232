%YAML:1.0
# The camera of the freiburg2 sequences (rgbd_dataset_freiburg2_*) of the TUM RGB-D
# benchmark (Sturm et al., IROS 2012): its published calibration.
# ORB-SLAM-style keys, read by eslam::load_camera_settings (sw/camera/camera.h)
# with cv::FileStorage.

Camera.name: "freiburg2"

# Pinhole intrinsics in pixels, for 640x480 images.
Camera.fx: 520.908620
Camera.fy: 521.007327
Camera.cx: 325.141442
Camera.cy: 249.701764

# OpenCV radial-tangential distortion of the raw images.
Camera.k1: 0.231222
Camera.k2: -0.784899
Camera.p1: -0.003257
Camera.p2: -0.000105
Camera.k3: 0.917205

Camera.width: 640
Camera.height: 480

# Depth PNG value per metre.
DepthMapFactor: 5000.0
