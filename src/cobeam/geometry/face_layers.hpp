#pragma once
// The face layers of a box sample: for each of its six faces, the particles whose initial centre
// lies within a thickness of the face plane. They are the regions that the boundary conditions
// act on (solver/constraints) and that the face measurements average over (measure/face_measure).
#include <array>
#include <cstdint>
#include <vector>

#include "cobeam/model/box.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

struct FaceLayers {
  double thickness = 0;                               // m
  std::array<std::vector<std::uint32_t>, 6> members;  // ascending particle ids, in face_names order
};

FaceLayers find_face_layers(const Particles& particles, const Box& box, double thickness);

}  // namespace cobeam
