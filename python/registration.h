// The check of a Python registration (hpn.builtin) before it is made: the
// declaration it stands for, `builtin KIND NAME SIGNATURE`, must be exactly
// one declaration that a domain could write, so that a registration that
// would make every later compile fail is refused where it is made. The front
// end itself judges it (docs/extending.md, "Declaring built-ins").
#pragma once
#include <string>

namespace hpn::python {

// "" when the registration is well formed; else what is wrong with it, with
// the declaration's line and a caret under the place. An empty or blank
// signature is refused like any other that a domain could not write.
// The entity types the signature names need not exist: each domain brings
// its own, and a registration over types a domain lacks is left out there.
std::string registration_error(const std::string& name, const std::string& kind,
                               const std::string& signature);

}  // namespace hpn::python
