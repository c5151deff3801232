// The lane count a lane block's test runs at: the model's -GLanes of the
// variant's "// verilator-params:" line (tests/rtl/CMakeLists.txt passes it as
// ESLAM_PARAM_Lanes), else the lane blocks' default, 4.
#pragma once

#ifdef ESLAM_PARAM_Lanes
inline constexpr int kLanes = ESLAM_PARAM_Lanes;
#else
inline constexpr int kLanes = 4;
#endif
