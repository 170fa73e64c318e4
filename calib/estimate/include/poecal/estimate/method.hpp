// The identification methods by name, and why an identification stopped.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace poecal {

enum class Method { ml, mim, tim, cm2, cm3, cm4, dh, robust };

/// Every method, in the order comparisons list them.
const std::vector<Method>& all_methods();
/// The baselines of docs/method.md, which identify in their own parameters.
bool is_baseline(Method method);

std::string_view method_name(Method method);
std::optional<Method> parse_method(std::string_view name);

/// Why the iteration stopped: the stopping rule of identify().
enum class StopReason { step_below_tolerance, rms_settled, max_iterations, no_descent, within_noise };
std::string_view stop_reason_name(StopReason reason);

}  // namespace poecal
