// The kernels of planner/prebuilt/kernels.hpp for scenario::IntersectionSpec<double, 150>.
#include "planner/prebuilt/kernels.hpp"

namespace vigil::planner {
VIGIL_PREBUILT_KERNELS(, scenario::IntersectionSpec<double, 150>);
}  // namespace vigil::planner
