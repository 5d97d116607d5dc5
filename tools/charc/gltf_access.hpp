// Reading a glTF model's accessors and extension values without trusting them: every accessor
// is bounds-checked against its buffer view and buffer (tinygltf checks little of that), types
// and component types are checked against what the attribute allows, and JSON values are
// looked up only where they have the right type (tinygltf::Value asserts otherwise).
#pragma once

#include <tiny_gltf.h>

#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace kiosk::charc {

// The accessor's elements as floats, `components` per element (normalised integer types scaled
// to 0..1 or -1..1, plain integers as their value). `what` names it in errors ("mesh 'Body'
// POSITION"). Sparse accessors are applied.
Result<std::vector<float>> read_floats(const tinygltf::Model& model, int accessor, int components,
                                       const std::string& what);

// Unsigned integer elements (indices, JOINTS_n), `components` per element.
Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int accessor, int components,
                                              const std::string& what);

// JSON helpers: nullptr (or nullopt) when `v` is not an object, has no such key, or the value
// has another type.
const tinygltf::Value* member(const tinygltf::Value& v, const std::string& key);
const tinygltf::Value* object_member(const tinygltf::Value& v, const std::string& key);
const tinygltf::Value* array_member(const tinygltf::Value& v, const std::string& key);
std::optional<int> int_member(const tinygltf::Value& v, const std::string& key);
std::optional<double> number_member(const tinygltf::Value& v, const std::string& key);
std::optional<std::string> string_member(const tinygltf::Value& v, const std::string& key);
const tinygltf::Value* element(const tinygltf::Value& array, std::size_t i);

}  // namespace kiosk::charc
