#pragma once
// Numbers in messages.

#include <string>

namespace castor {

/// `v` in std::ostream's default notation (the shorter of fixed and scientific, trailing zeros
/// dropped) with `significant_digits`. The default 6 echoes a value as a user would type it;
/// a limit derived from the inputs needs fewer, a value compared with another one more.
std::string numberText(double v, int significant_digits = 6);

}  // namespace castor
