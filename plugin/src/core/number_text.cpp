#include "castor/core/number_text.hpp"

#include <sstream>

namespace castor {

std::string numberText(double v, int significant_digits) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << v;
  return s.str();
}

}  // namespace castor
