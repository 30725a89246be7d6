#include <stdexcept>
#include <string>

#include "arap/volume_mesh.h"

namespace arap {

std::string volumeFormatExtension(VolumeFormat format) {
  switch (format) {
    case VolumeFormat::Medit:
      return ".mesh";
    case VolumeFormat::Gmsh:
      return ".msh";
    case VolumeFormat::TetGen:
      return ".node";
  }
  return "";
}

VolumeDocument VolumeDocument::withPositions(const Positions& moved) const {
  if (moved.rows() != positions.rows()) {
    throw std::invalid_argument("withPositions: the volume mesh has " + std::to_string(positions.rows()) +
                                " vertices, but " + std::to_string(moved.rows()) + " positions were given.");
  }
  VolumeDocument copy = *this;
  copy.positions = moved;
  return copy;
}

}  // namespace arap
