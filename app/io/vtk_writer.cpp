#include "app/io/vtk_writer.h"

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace overtop::app {
namespace {

// Raw appended data is written straight from memory, so the file is only correct on
// little-endian hosts (every machine this project targets).
static_assert(std::endian::native == std::endian::little,
              "VtkSeriesWriter writes memory as little-endian VTK data");

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::runtime_error io_error(const std::string& what, const std::filesystem::path& path, int err) {
  return std::runtime_error(what + " '" + path.string() + "': " + std::strerror(err));
}

// Writes through a temporary file and renames it into place, so a reader (or an interrupted
// run) never sees a half-written file.
void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(tmp.c_str(), "wb"));
    if (!file) throw io_error("cannot create VTK file", tmp, errno);
    if (std::fwrite(content.data(), 1, content.size(), file.get()) != content.size() ||
        std::fflush(file.get()) != 0)
      throw io_error("cannot write VTK file", tmp, errno);
    if (std::fclose(file.release()) != 0) throw io_error("cannot close VTK file", tmp, errno);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw io_error("cannot rename VTK file into", path, ec.value());
}

// One DataArray of the appended block: its XML attributes and its raw bytes.
class AppendedData {
 public:
  // Adds an array and returns its <DataArray .../> element (offset into the appended block).
  template <class T>
  std::string add(const char* vtk_type, const std::string& name, int components,
                  const std::vector<T>& values) {
    std::string element = "<DataArray type=\"" + std::string(vtk_type) + "\"";
    if (!name.empty()) element += " Name=\"" + name + "\"";
    element += " NumberOfComponents=\"" + std::to_string(components) + "\" NumberOfTuples=\"" +
               std::to_string(values.size() / components) +
               "\" format=\"appended\" offset=\"" + std::to_string(bytes_.size()) + "\"/>\n";
    // header_type="UInt64": each block starts with its byte count.
    const std::uint64_t size = values.size() * sizeof(T);
    bytes_.append(reinterpret_cast<const char*>(&size), sizeof size);
    bytes_.append(reinterpret_cast<const char*>(values.data()), size);
    return element;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

void check_size(const char* name, std::size_t size, std::size_t n) {
  if (size != n)
    throw std::invalid_argument("snapshot array '" + std::string(name) + "' has " +
                                std::to_string(size) + " entries for " + std::to_string(n) +
                                " particles");
}

// Field names in the .vtp: the preset's spelling, except Speed, whose preset name "velocity"
// would clash with the velocity vector.
std::string array_name(solver::Field f) {
  return f == solver::Field::Speed ? "speed" : solver::field_name(f);
}

// Shortest text that reads back as the same double, so the .pvd times equal the snapshots'.
std::string format_time(double t) { return fmt::format("{}", t); }

std::string polydata_file(const solver::Snapshot& s) {
  using solver::Field;
  const std::size_t n = s.size();
  check_size("y", s.y.size(), n);
  check_size("vx", s.vx.size(), n);
  check_size("vy", s.vy.size(), n);
  check_size("id", s.id.size(), n);
  check_size("kind", s.kind.size(), n);
  for (int f = 0; f < solver::kFieldCount; ++f)
    if (!s.fields[f].empty()) check_size(solver::field_name(Field(f)), s.fields[f].size(), n);

  AppendedData data;
  std::string point_data;

  std::vector<float> vec3(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    vec3[3 * i] = s.vx[i];
    vec3[3 * i + 1] = s.vy[i];
    vec3[3 * i + 2] = 0.0f;
  }
  point_data += data.add("Float32", "velocity", 3, vec3);
  const auto& pressure = s.field(Field::Pressure);
  if (!pressure.empty()) point_data += data.add("Float32", "pressure", 1, pressure);
  const auto& density_error = s.field(Field::DensityError);
  if (!density_error.empty()) {
    std::vector<float> density(n);
    for (std::size_t i = 0; i < n; ++i) density[i] = s.rho0 * (1.0f + density_error[i]);
    point_data += data.add("Float32", "density", 1, density);
  }
  std::vector<std::uint8_t> kind(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::uint8_t>(s.kind[i]);
  point_data += data.add("UInt8", "kind", 1, kind);
  point_data += data.add("Int32", "id", 1, s.id);
  for (int f = 0; f < solver::kFieldCount; ++f)
    if (Field(f) != Field::Pressure && !s.fields[f].empty())
      point_data += data.add("Float32", array_name(Field(f)), 1, s.fields[f]);

  for (std::size_t i = 0; i < n; ++i) {
    vec3[3 * i] = s.x[i];
    vec3[3 * i + 1] = s.y[i];
    vec3[3 * i + 2] = 0.0f;
  }
  const std::string points = data.add("Float32", "", 3, vec3);

  // One vertex cell per particle, so ParaView shows the points without a Glyph filter.
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  const std::string verts = data.add("Int64", "connectivity", 1, connectivity) +
                            data.add("Int64", "offsets", 1, offsets);
  // ParaView also takes the time from a "TimeValue" field array when a .vtp is opened alone.
  const std::string field_data = data.add("Float64", "TimeValue", 1, std::vector<double>{s.time});

  const std::string count = std::to_string(n);
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "<PolyData>\n"
      "<FieldData>\n" + field_data + "</FieldData>\n"
      "<Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
      "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      "<PointData Vectors=\"velocity\"" + (pressure.empty() ? "" : " Scalars=\"pressure\"") +
      ">\n" + point_data + "</PointData>\n"
      "<Points>\n" + points + "</Points>\n"
      "<Verts>\n" + verts + "</Verts>\n"
      "</Piece>\n"
      "</PolyData>\n"
      "<AppendedData encoding=\"raw\">\n_";
  xml += data.bytes();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  return xml;
}

std::string vtp_name(std::size_t index) { return fmt::format("particles_{:06d}.vtp", index); }

}  // namespace

VtkSeriesWriter::VtkSeriesWriter(std::filesystem::path run_dir, std::vector<double> earlier_times)
    : run_dir_(std::move(run_dir)), times_(std::move(earlier_times)) {
  std::error_code ec;
  std::filesystem::create_directories(run_dir_ / "vtk", ec);
  if (ec) throw io_error("cannot create VTK folder", run_dir_ / "vtk", ec.value());
}

void VtkSeriesWriter::write(const solver::Snapshot& snapshot) {
  write_file_atomically(run_dir_ / "vtk" / vtp_name(times_.size()), polydata_file(snapshot));
  times_.push_back(snapshot.time);
  write_collection();
}

void VtkSeriesWriter::finish() { write_collection(); }

void VtkSeriesWriter::write_collection() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "<Collection>\n";
  for (std::size_t i = 0; i < times_.size(); ++i)
    xml += "<DataSet timestep=\"" + format_time(times_[i]) + "\" group=\"\" part=\"0\" file=\"vtk/" +
           vtp_name(i) + "\"/>\n";
  xml += "</Collection>\n</VTKFile>\n";
  write_file_atomically(run_dir_ / "particles.pvd", xml);
}

}  // namespace overtop::app
