#include "sphflume/io/scene.hpp"

namespace sphflume {

double Scene::particle_bound() const {
  const double dx = numerics.dx;
  return (tank.length + 8 * dx) * (tank.height + 8 * dx) / (dx * dx);
}

}  // namespace sphflume
