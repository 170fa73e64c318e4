#include "poecal/estimate/method.hpp"

namespace poecal {

std::string_view method_name(Method method) {
  switch (method) {
    case Method::ml: return "ml";
    case Method::mim: return "mim";
    case Method::tim: return "tim";
    case Method::cm2: return "cm2";
    case Method::cm3: return "cm3";
    case Method::cm4: return "cm4";
    case Method::dh: return "dh";
    case Method::robust: return "robust";
  }
  return "?";
}

const std::vector<Method>& all_methods() {
  static const std::vector<Method> methods{Method::tim, Method::mim, Method::ml,  Method::robust,
                                           Method::cm2, Method::cm3, Method::cm4, Method::dh};
  return methods;
}

bool is_baseline(Method method) {
  return method == Method::cm2 || method == Method::cm3 || method == Method::cm4 || method == Method::dh;
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : all_methods())
    if (method_name(m) == name) return m;
  return std::nullopt;
}

std::string_view stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::step_below_tolerance: return "step below tolerance";
    case StopReason::rms_settled: return "rms settled";
    case StopReason::max_iterations: return "maximum iterations";
    case StopReason::no_descent: return "no step lowers the cost";
    case StopReason::within_noise: return "steps within the noise";
  }
  return "?";
}

}  // namespace poecal
