#include "app/error_boundary.hpp"

#include <yaml-cpp/exceptions.h>

#include <filesystem>
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "planner_host/io/input_error.hpp"

namespace cograsp::cli {

int run_guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const io::InputError& e) {
    std::cerr << "cograsp: error: " << e.what() << '\n';
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "cograsp: error: " << e.path1().string() << ": " << e.code().message() << '\n';
  } catch (const YAML::Exception& e) {
    std::cerr << "cograsp: error: YAML input: " << e.what() << '\n';
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "cograsp: error: JSON input: " << e.what() << '\n';
  } catch (const std::invalid_argument& e) {
    std::cerr << "cograsp: error: " << e.what() << '\n';
  } catch (const std::bad_alloc&) {
    std::cerr << "cograsp: error: the input asks for more memory than this machine has (a grid or a file too "
                 "large?)\n";
  } catch (const std::exception& e) {
    std::cerr << "cograsp: internal error (not caused by the input; please report it): " << e.what() << '\n';
    return kExitInternal;
  } catch (...) {
    std::cerr << "cograsp: internal error (not caused by the input; please report it): unknown exception\n";
    return kExitInternal;
  }
  return kExitBadInput;
}

}  // namespace cograsp::cli
