#include "exit_status.hpp"

#include <iostream>

#include "srlv/core/error.hpp"

namespace srlv::wire {

int exit_status_of(const std::exception& e) {
  return dynamic_cast<const InputError*>(&e) != nullptr ? kExitBadInput : kExitFailure;
}

int exit_status_of(std::exception_ptr e) {
  if (!e) return kExitOk;
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return exit_status_of(x);
  } catch (...) {
    return kExitFailure;
  }
}

int run_main(const std::function<int()>& body, const ErrorPrefixes& prefixes) {
  try {
    return body();
  } catch (const std::exception& e) {
    const int status = exit_status_of(e);
    std::cerr << (status == kExitBadInput ? prefixes.bad_input : prefixes.internal) << ": " << e.what() << '\n';
    return status;
  }
}

}  // namespace srlv::wire
