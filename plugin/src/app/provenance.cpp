#include "castor/app/provenance.hpp"

#include <LinearMath/btScalar.h>

#include "castor_git_commit.hpp"  // generated at build time: CASTOR_GIT_COMMIT

namespace castor::app {

Provenance provenance() {
  Provenance p;
  p.castor_version = CASTOR_VERSION;
  p.git_commit = CASTOR_GIT_COMMIT;
  const int v = btGetVersion();  // e.g. 324 for 3.24
  p.bullet_version = std::to_string(v / 100) + "." + (v % 100 < 10 ? "0" : "") + std::to_string(v % 100);
  p.bullet_precision = sizeof(btScalar) == sizeof(double) ? "double" : "single";
  p.compiler = CASTOR_COMPILER;
  p.build_type = CASTOR_BUILD_TYPE;
  return p;
}

std::string versionText() {
  const Provenance p = provenance();
  return "castor " + p.castor_version + "\ncommit " + p.git_commit + "\nBullet " + p.bullet_version + " (" + p.bullet_precision +
         " precision)\ncompiler " + p.compiler + "\nbuild type " + (p.build_type.empty() ? std::string("(none)") : p.build_type);
}

}  // namespace castor::app
