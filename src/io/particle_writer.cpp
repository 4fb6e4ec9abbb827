#include "sphflume/io/particle_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <stdexcept>

#include <hdf5.h>

#include "hdf5_arrays.hpp"

namespace sphflume {

namespace {
std::string group_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/snapshot_%06d", k);
  return buf;
}

}  // namespace

ParticleWriter::ParticleWriter(const std::string& dir)
    : dir_(dir), h5_path_(dir + "/particles.h5"), xdmf_path_(dir + "/particles.xdmf") {
  file_ = H5Fcreate(h5_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error(h5_path_ + ": cannot create the HDF5 file");
}

ParticleWriter::ParticleWriter(const std::string& dir, int keep)
    : dir_(dir), h5_path_(dir + "/particles.h5"), xdmf_path_(dir + "/particles.xdmf") {
  file_ = H5Fopen(h5_path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error(h5_path_ + ": cannot open the snapshots to go on with them");
  try {
    for (int k = 0;; ++k) {
      const std::string g = group_name(k);
      if (H5Lexists(file_, g.c_str(), H5P_DEFAULT) <= 0) {
        if (k < keep)
          throw std::runtime_error(h5_path_ + ": " + std::to_string(k) + " snapshots, the checkpoint counts " +
                                   std::to_string(keep));
        break;
      }
      if (k >= keep) {  // written after the checkpoint: the resumed run writes it again
        if (H5Ldelete(file_, g.c_str(), H5P_DEFAULT) < 0) throw std::runtime_error(h5_path_ + ": cannot drop " + g);
        continue;
      }
      const h5::Handle grp(H5Gopen2(file_, g.c_str(), H5P_DEFAULT), H5Gclose);
      if (grp.id < 0) throw std::runtime_error(h5_path_ + ": cannot open " + g);
      times_.push_back(h5::read_attribute<double>(grp.id, "time", h5_path_ + g));
      counts_.push_back(h5::read_array<std::int32_t>(grp.id, "id", h5_path_ + g).size());
      has_eddy_viscosity_.push_back(H5Lexists(grp.id, "nu_t", H5P_DEFAULT) > 0);
    }
    write_xdmf();
  } catch (...) {
    H5Fclose(file_);  // no destructor for a half-built writer
    throw;
  }
}

ParticleWriter::~ParticleWriter() {
  if (file_ >= 0) H5Fclose(file_);
}

void ParticleWriter::write(const Particles& p, const TaitEos& eos, double t, const std::vector<double>& eddy_viscosity) {
  const std::size_t n = p.size();
  // Snapshots list the particles by id (the storage order changes with every cell sort); ids have gaps once
  // stability.leaked = "remove" has taken particles out.
  std::vector<std::size_t> at(n);  // at[k] = storage index of the k-th smallest id
  std::iota(at.begin(), at.end(), std::size_t{0});
  std::sort(at.begin(), at.end(), [&p](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  auto gather = [&](const std::vector<double>& v) {
    std::vector<double> out(n);
    for (std::size_t k = 0; k < n; ++k) out[k] = v[at[k]];
    return out;
  };
  std::vector<double> pressure(n), position(3 * n);
  std::vector<std::int32_t> ids(n);
  std::vector<std::uint8_t> kinds(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = at[k];
    pressure[k] = tait_pressure(eos, p.rho[i]);
    position[3 * k] = p.x[i];
    position[3 * k + 1] = 0.0;
    position[3 * k + 2] = p.z[i];
    ids[k] = p.id[i];
    kinds[k] = static_cast<std::uint8_t>(p.kind[i]);
  }
  const int k = static_cast<int>(times_.size());
  const h5::Handle group(H5Gcreate2(file_, group_name(k).c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  const hid_t g = group.id;
  if (g < 0) throw std::runtime_error(h5_path_ + ": cannot create group " + group_name(k));
  h5::write_attribute(g, "time", t);
  h5::write_attribute(g, "mass", p.mass);  // what a volume sum m / rho needs (tools/strip_volume_level.py)
  h5::write_array(g, "x", gather(p.x));
  h5::write_array(g, "z", gather(p.z));
  h5::write_array(g, "u", gather(p.u));
  h5::write_array(g, "w", gather(p.w));
  h5::write_array(g, "rho", gather(p.rho));
  h5::write_array(g, "p", pressure);
  h5::write_array(g, "kind", kinds);
  h5::write_array(g, "id", ids);
  h5::write_array(g, "position", position, 3);
  if (!eddy_viscosity.empty()) h5::write_array(g, "nu_t", gather(eddy_viscosity));
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  times_.push_back(t);
  counts_.push_back(n);
  has_eddy_viscosity_.push_back(!eddy_viscosity.empty());
  write_xdmf();
}

void ParticleWriter::write_xdmf() const {
  std::ofstream x(xdmf_path_ + ".tmp");
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    const std::string g = group_name(static_cast<int>(k));
    const std::size_t n = counts_[k];
    x << " <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n  <Time Value=\"" << times_[k] << "\"/>\n"
      << "  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
      << "  <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" "
      << "Format=\"HDF\">particles.h5:" << g << "/position</DataItem></Geometry>\n";
    auto attr = [&](const char* name, const char* type, int prec) {
      x << "  <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << n
        << "\" NumberType=\"" << type << "\" Precision=\"" << prec << "\" Format=\"HDF\">particles.h5:" << g << "/"
        << name << "</DataItem></Attribute>\n";
    };
    attr("u", "Float", 8);
    attr("w", "Float", 8);
    attr("rho", "Float", 8);
    attr("p", "Float", 8);
    attr("kind", "UChar", 1);
    attr("id", "Int", 4);
    if (has_eddy_viscosity_[k]) attr("nu_t", "Float", 8);
    x << " </Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  x.close();
  std::rename((xdmf_path_ + ".tmp").c_str(), xdmf_path_.c_str());
}

}  // namespace sphflume
