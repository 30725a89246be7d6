// The shaders read every vertex attribute where the renderer feeds it: one table, and the shaders agree with it.

#include "vertex_attributes.h"

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <string>

#include "shader_library.h"

namespace arap::viewer {
namespace {

TEST(VertexAttributes, EveryVertexShaderReadsEachAtItsLocationWithItsSize) {
  const std::map<std::string, int> components{{"float", 1}, {"vec2", 2}, {"vec3", 3}, {"vec4", 4}};
  const std::regex declaration(R"(layout\s*\(\s*location\s*=\s*(\d+)\s*\)\s*in\s+(\w+)\s+(\w+)\s*;)");
  const std::regex anyInput(R"((^|\n)[^/\n]*\bin\s+\w+\s+a_\w+)");
  std::set<std::string> read;
  int vertexShaders = 0;
  for (const EmbeddedShader& shader : embeddedShaders()) {
    const std::string name = shader.name;
    if (name.size() < 5 || name.compare(name.size() - 5, 5, ".vert") != 0) continue;
    ++vertexShaders;
    const std::string source = shader.source;
    int declared = 0;
    for (std::sregex_iterator it(source.begin(), source.end(), declaration), end; it != end; ++it, ++declared) {
      const std::string attribute = (*it)[3];
      const VertexAttribute* known = nullptr;
      for (const VertexAttribute& candidate : kVertexAttributes) {
        if (attribute == candidate.name) known = &candidate;
      }
      ASSERT_NE(known, nullptr) << name << " reads " << attribute << ", which vertex_attributes.h does not name";
      EXPECT_EQ(std::stoul((*it)[1]), known->location) << name << ": " << attribute;
      ASSERT_EQ(components.count((*it)[2]), 1u) << name << ": " << attribute << " is a " << (*it)[2];
      EXPECT_EQ(components.at((*it)[2]), known->components) << name << ": " << attribute;
      read.insert(attribute);
    }
    // An attribute without a location would be placed by the driver, wherever it likes.
    EXPECT_EQ(std::distance(std::sregex_iterator(source.begin(), source.end(), anyInput), std::sregex_iterator()),
              declared)
        << name << " reads an attribute without layout(location = ...)";
  }
  EXPECT_GE(vertexShaders, 3);
  for (const VertexAttribute& attribute : kVertexAttributes) {
    EXPECT_EQ(read.count(attribute.name), 1u) << attribute.name << " is read by no shader";
  }
}

TEST(VertexAttributes, HaveLocationsOfTheirOwn) {
  std::set<unsigned> locations;
  for (const VertexAttribute& attribute : kVertexAttributes) {
    EXPECT_TRUE(locations.insert(attribute.location).second) << attribute.name;
    EXPECT_LT(attribute.location, 16u) << attribute.name << ": OpenGL 3.3 promises 16 locations";
  }
}

}  // namespace
}  // namespace arap::viewer
