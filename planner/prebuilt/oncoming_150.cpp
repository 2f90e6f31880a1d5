// The kernels of planner/prebuilt/kernels.hpp for scenario::OncomingSpec<double, 150>.
#include "planner/prebuilt/kernels.hpp"

namespace vigil::planner {
VIGIL_PREBUILT_KERNELS(, scenario::OncomingSpec<double, 150>);
}  // namespace vigil::planner
