target_sources(eslam_model PRIVATE
  pyramid.cpp fast.cpp harris.cpp nms.cpp smooth.cpp orientation.cpp descriptor.cpp
  top_n.cpp extractor.cpp)
