#pragma once
// The time and memory budgets tests hold lucent to, widened in sanitizer builds
// (scripts/sanitize.sh): ASan and UBSan run the code 2-4x slower and give the heap redzones
// and a quarantine. A normal build checks the budgets as stated.
namespace lucent::test {

#ifdef LUCENT_SANITIZED
inline constexpr double kBudgetScale = 4;
#else
inline constexpr double kBudgetScale = 1;
#endif

// `seconds` (or MiB) as a test may allow them in this build.
constexpr double budget(double amount) { return amount * kBudgetScale; }

}  // namespace lucent::test
