// The kernels of planner/prebuilt/kernels.hpp for scenario::OncomingSpec<double, 100>.
#include "planner/prebuilt/kernels.hpp"

namespace vigil::planner {
VIGIL_PREBUILT_KERNELS(, scenario::OncomingSpec<double, 100>);
}  // namespace vigil::planner
