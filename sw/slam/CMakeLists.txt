target_sources(eslam_slam PRIVATE
  front_end.cpp golden_front_end.cpp opencv_front_end.cpp accelerator_front_end.cpp frame.cpp map.cpp motion_model.cpp
  local_map_matcher.cpp pose_estimator.cpp analytic_costs.cpp pose_optimizer.cpp keyframe_policy.cpp
  map_updater.cpp covisibility.cpp local_map.cpp map_point_fusion.cpp point_descriptors.cpp rolling_shutter.cpp local_bundle_adjuster.cpp tracker.cpp frame_prefetcher.cpp runner.cpp
  tum_frame_source.cpp)
