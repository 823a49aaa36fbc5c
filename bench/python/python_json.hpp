// Python values <-> the project's JSON values (bench/io/json_output.hpp, json_reader.hpp), for the
// module's boundary: requests and results go to Python as dicts, lists, str, int, float, bool and
// None; what Python hands in (a scenario dict, a registered solver's answer, segments) is read by
// the same readers and rules as a file. The caller holds the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "bench/io/json_output.hpp"
#include "bench/io/json_reader.hpp"

namespace smoothbench::python {

/// Objects become dicts (member order kept), arrays lists, numbers int or float.
pybind11::object toPython(const OutputJson& value);

/// dict (str keys), list, tuple, str, int, float, bool and None as they are; anything with a
/// tolist() (a numpy array or scalar) as what that returns. A non-finite float becomes the
/// project's text "nan", "inf" or "-inf". Throws pybind11::value_error naming `where` and the
/// path inside it for a value that has no JSON form (a set, an object, a non-str key).
InputJson fromPython(pybind11::handle value, const std::string& where);

}  // namespace smoothbench::python
