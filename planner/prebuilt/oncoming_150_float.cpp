// The kernels of planner/prebuilt/kernels.hpp for scenario::OncomingSpec<float, 150>.
#include "planner/prebuilt/kernels.hpp"

namespace vigil::planner {
VIGIL_PREBUILT_KERNELS(, scenario::OncomingSpec<float, 150>);
}  // namespace vigil::planner
