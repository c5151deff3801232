target_sources(eslam_model PRIVATE
  pyramid.cpp fast.cpp harris.cpp nms.cpp smooth.cpp orientation.cpp descriptor.cpp
  top_n.cpp rank_order.cpp extractor.cpp)
