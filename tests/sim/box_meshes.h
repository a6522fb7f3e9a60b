// Every object drawn as its own bounding box (one unit box mesh the renderer scales), for
// render tests that care about where objects are, not what they look like.
#pragma once

#include <gtest/gtest.h>

#include "sim/render/primitives.h"
#include "sim/render/renderer.h"

namespace cogddn::test {

class BoxMeshes {
 public:
  BoxMeshes() {
    auto box = sim::make_primitive("box", {1, 1, 1}, {0.6f, 0.5f, 0.4f});
    EXPECT_TRUE(box.ok()) << box.error().message();
    if (box.ok()) mesh_ = std::move(box).value();
  }
  sim::MeshLookup lookup() const {
    return [this](const std::string&, const std::string&) -> const sim::Mesh& { return mesh_; };
  }

 private:
  sim::Mesh mesh_;
};

}  // namespace cogddn::test
