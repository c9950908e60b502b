#include "cobeam/packing/pair_search.hpp"

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {

SearchPoints search_points(const Packing& packing, double reach) {
  SearchPoints s;
  s.box = packing.box;
  const std::size_t n = packing.size();
  s.x = packing.centre;
  s.index.resize(n);
  for (std::size_t k = 0; k < n; ++k) s.index[k] = static_cast<std::uint32_t>(k);
  s.image.assign(n, ImageOffset{0, 0, 0});
  if (!any_periodic(packing.periodic)) return s;
  const Vec3 size = packing.box.size();
  for (int a = 0; a < 3; ++a)
    if (packing.periodic[static_cast<std::size_t>(a)] && size[a] <= 2.0 * reach)
      throw UserError(fmt::format("a periodic cell's edge ({} = {:g} m) must exceed twice the bonding reach, "
                                  "2 (2 R_max + gap) = {:g} m: make the box larger or the spheres smaller",
                                  static_cast<char>('x' + a), size[a], 2.0 * reach));
  s.box.lo -= Vec3::Constant(reach);
  s.box.hi += Vec3::Constant(reach);
  for (int nx = -1; nx <= 1; ++nx)
    for (int ny = -1; ny <= 1; ++ny)
      for (int nz = -1; nz <= 1; ++nz) {
        const ImageOffset image{static_cast<std::int8_t>(nx), static_cast<std::int8_t>(ny),
                                static_cast<std::int8_t>(nz)};
        bool ghost = (nx | ny | nz) != 0;
        for (std::size_t a = 0; a < 3; ++a) ghost = ghost && (image[a] == 0 || packing.periodic[a]);
        if (!ghost) continue;
        const Vec3 shift = Vec3(nx, ny, nz).cwiseProduct(size);
        for (std::size_t k = 0; k < n; ++k) {
          const Vec3 x = packing.centre[k] + shift;
          if (!((x.array() >= s.box.lo.array()).all() && (x.array() <= s.box.hi.array()).all())) continue;
          s.x.push_back(x);
          s.index.push_back(static_cast<std::uint32_t>(k));
          s.image.push_back(image);
        }
      }
  return s;
}

}  // namespace cobeam
