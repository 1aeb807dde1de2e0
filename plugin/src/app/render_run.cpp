#include "castor/app/render_run.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "castor/core/data_paths.hpp"
#include "castor/core/errors.hpp"
#include "render_module_abi.hpp"

// The renderer is a module loaded on the first render (docs/architecture.md §3): linked in,
// OpenGL, LLVM and FFmpeg's libraries would be loaded and relocated by every castor process,
// rendering or not, and each forked sweep run would bind their symbols again.

namespace castor::app {

namespace fs = std::filesystem;

namespace {

struct LoadedModule {
  render::module::RunFunction run = nullptr;
  std::string problem;  // why no module could be used; "" once loaded
};

// Where this code was loaded from: castor, the Python extension or a user's program.
fs::path ownBinaryDir() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownBinaryDir), &info) == 0 || !info.dli_fname) return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p.parent_path();
}

// CASTOR_RENDER_MODULE alone if set; else the installed layout next to this binary
// (bin/castor -> lib/castor/), the build tree's module, the configured install path.
std::vector<std::string> candidates() {
  if (const char* env = std::getenv("CASTOR_RENDER_MODULE"); env && *env) return {env};
  std::vector<std::string> c;
  if (const fs::path dir = ownBinaryDir(); !dir.empty())
    c.push_back((dir / CASTOR_RENDER_MODULE_FROM_BINDIR).lexically_normal().string());
  // The prefix an installed castor was loaded from (core/data_paths.hpp): the Python module in
  // lib/python3*/.../castor/ is no bin/ away from it.
  if (const std::string prefix = installPrefix(); !prefix.empty())
    c.push_back((fs::path(prefix) / CASTOR_RENDER_MODULE_FROM_PREFIX).string());
  c.push_back(CASTOR_RENDER_MODULE_BUILD_PATH);
  c.push_back(CASTOR_RENDER_MODULE_INSTALL_PATH);
  return c;
}

LoadedModule load() {
  LoadedModule m;
  const std::string want = render::module::tag();
  std::string tried;
  for (const std::string& path : candidates()) {
    std::string why;
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      why = "no such file";
    } else if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      const auto tag = reinterpret_cast<render::module::TagFunction>(dlsym(h, render::module::kTagSymbol));
      const auto run = reinterpret_cast<render::module::RunFunction>(dlsym(h, render::module::kRunSymbol));
      if (!tag || !run) {
        why = "not castor's renderer module (no " + std::string(render::module::kRunSymbol) + ")";
      } else if (tag() != want) {
        why = "built by another castor build (" + std::string(tag()) + ")";
      } else {
        m.run = run;  // kept loaded for the life of the process
        return m;
      }
      dlclose(h);
    } else {
      const char* e = dlerror();
      why = e ? e : "dlopen failed";
    }
    tried += (tried.empty() ? "" : "; ") + path + ": " + why;
  }
  m.problem = "castor's renderer module (libcastor_render.so) could not be loaded: " + tried +
              " (set CASTOR_RENDER_MODULE to its path, or reinstall castor)";
  return m;
}

}  // namespace

RenderRunResult renderRun(const std::string& run_dir, const RenderRunOptions& options) {
  static std::once_flag once;
  static LoadedModule module;
  std::call_once(once, [] { module = load(); });
  if (!module.run) throw std::runtime_error(module.problem);
  RenderRunResult result;
  render::module::Error e;
  module.run(run_dir, options, result, e);
  using Kind = render::module::Error::Kind;
  switch (e.kind) {
    case Kind::none: return result;
    case Kind::input: throw InputError(e.file, e.where, e.detail);
    case Kind::write: throw WriteError(e.path, e.held, e.reason);
    case Kind::other: break;
  }
  throw std::runtime_error(e.message);
}

}  // namespace castor::app
