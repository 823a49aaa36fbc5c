#include "python_json.hpp"

#include <cmath>
#include <utility>

namespace py = pybind11;

namespace smoothbench::python {

py::object toPython(const OutputJson& value) {
  switch (value.type()) {
    case OutputJson::value_t::object: {
      py::dict out;
      for (const auto& [key, member] : value.items()) out[py::str(key)] = toPython(member);
      return out;
    }
    case OutputJson::value_t::array: {
      py::list out(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) out[i] = toPython(value[i]);
      return out;
    }
    case OutputJson::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case OutputJson::value_t::boolean:
      return py::bool_(value.get<bool>());
    case OutputJson::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case OutputJson::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case OutputJson::value_t::number_float:
      return py::float_(value.get<double>());
    default:
      return py::none();
  }
}

namespace {

InputJson fromPythonAt(py::handle value, const std::string& where, const std::string& path,
                       int depth) {
  const auto fail = [&](const std::string& rule) -> InputJson {
    throw py::value_error(where + ": " + (path.empty() ? "top level" : "field '" + path + "'") +
                          " = " + std::string(py::repr(value)) + ": " + rule);
  };
  if (depth > 64) return fail("is nested too deeply");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      return fail("is an integer beyond 64 bits");
    }
  }
  if (py::isinstance<py::float_>(value)) {
    const double number = value.cast<double>();
    if (std::isnan(number)) return "nan";
    if (std::isinf(number)) return number > 0 ? "inf" : "-inf";
    return number;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    InputJson out = InputJson::object();
    for (const auto& [key, member] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(key)) fail("has a key that is not a str");
      const std::string name = key.cast<std::string>();
      out[name] = fromPythonAt(member, where, path.empty() ? name : path + "." + name, depth + 1);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    InputJson out = InputJson::array();
    std::size_t index = 0;
    for (py::handle element : value) {
      out.push_back(
          fromPythonAt(element, where, path + "[" + std::to_string(index) + "]", depth + 1));
      ++index;
    }
    return out;
  }
  if (py::hasattr(value, "tolist")) {  // numpy arrays and scalars
    return fromPythonAt(value.attr("tolist")(), where, path, depth + 1);
  }
  return fail("has no JSON form (expected a dict, list, tuple, str, int, float, bool or None)");
}

}  // namespace

InputJson fromPython(py::handle value, const std::string& where) {
  return fromPythonAt(value, where, "", 0);
}

}  // namespace smoothbench::python
