/** @file
 *  @brief VTU/PVD writer. */
#include "io/vtu_writer.hpp"

#include <fmt/format.h>
#include <cstring>

#include "io/atomic_file.hpp"

namespace fragsph {

namespace {
/// Collects data arrays and their XML headers with the byte offsets of the appended block.
class Appended {
public:
    template <class T>
    void add(std::string& xml, const char* vtk_type, const char* name, int comps,
             const std::vector<T>& data) {
        xml += fmt::format(
            "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
            "offset=\"{}\"/>\n",
            vtk_type, name, comps, blob_.size());
        const std::uint64_t bytes = data.size() * sizeof(T);
        append(&bytes, sizeof bytes);
        append(data.data(), bytes);
    }
    const std::string& blob() const { return blob_; }

private:
    void append(const void* p, std::size_t n) { blob_.append(static_cast<const char*>(p), n); }
    std::string blob_;
};
}  // namespace

std::string vtu_document(const Particles& P, const Material& mat,
                         const std::vector<std::uint32_t>& fragment_id) {
    const std::size_t n = P.n_real;
    std::vector<double> pts(3 * n), vel(3 * n), stress(6 * n), vm(n), temp(n);
    std::vector<double> mass(P.mass.begin(), P.mass.begin() + n), rho(P.rho.begin(), P.rho.begin() + n);
    std::vector<double> pres(P.p.begin(), P.p.begin() + n), epsp(P.eps_p.begin(), P.eps_p.begin() + n);
    std::vector<double> eint(P.e.begin(), P.e.begin() + n);
    std::vector<std::uint8_t> failed(P.failed.begin(), P.failed.begin() + n), types(n, 1);  // VTK_VERTEX
    std::vector<std::int64_t> conn(n), offs(n);
    std::vector<std::int32_t> frag(n);
    for (std::size_t i = 0; i < n; ++i) {
        pts[3 * i] = P.r.x[i], pts[3 * i + 1] = P.r.y[i], pts[3 * i + 2] = P.r.z[i];
        vel[3 * i] = P.v.x[i], vel[3 * i + 1] = P.v.y[i], vel[3 * i + 2] = P.v.z[i];
        const Sym6 S = P.S.get(i);
        // ParaView's symmetric-tensor order is XX, YY, ZZ, XY, YZ, XZ.
        const double sig[6] = {S[0] - P.p[i], S[1] - P.p[i], S[2] - P.p[i], S[3], S[5], S[4]};
        for (int c = 0; c < 6; ++c) stress[6 * i + c] = sig[c];
        vm[i] = von_mises(S);
        temp[i] = mat.temperature(P.e[i]);
        conn[i] = static_cast<std::int64_t>(i), offs[i] = static_cast<std::int64_t>(i + 1);
        frag[i] = i < fragment_id.size() ? static_cast<std::int32_t>(fragment_id[i]) : -1;
    }
    std::string xml =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
    xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
    Appended ap;
    xml += "      <Points>\n";
    ap.add(xml, "Float64", "Points", 3, pts);
    xml += "      </Points>\n      <Cells>\n";
    ap.add(xml, "Int64", "connectivity", 1, conn);
    ap.add(xml, "Int64", "offsets", 1, offs);
    ap.add(xml, "UInt8", "types", 1, types);
    xml += "      </Cells>\n      <PointData>\n";
    ap.add(xml, "Float64", "mass", 1, mass);
    ap.add(xml, "Float64", "velocity", 3, vel);
    ap.add(xml, "Float64", "density", 1, rho);
    ap.add(xml, "Float64", "pressure", 1, pres);
    ap.add(xml, "Float64", "stress", 6, stress);
    ap.add(xml, "Float64", "von_mises", 1, vm);
    ap.add(xml, "Float64", "plastic_strain", 1, epsp);
    ap.add(xml, "Float64", "temperature", 1, temp);
    ap.add(xml, "Float64", "internal_energy", 1, eint);
    ap.add(xml, "UInt8", "failed", 1, failed);
    ap.add(xml, "Int32", "fragment_id", 1, frag);
    xml += "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
    xml += ap.blob();
    xml += "\n  </AppendedData>\n</VTKFile>\n";
    return xml;
}

void VtuSeries::write(const Propagator& prop, const std::vector<std::uint32_t>& fragment_id) {
    const std::string name = fmt::format("particles_{:04d}.vtu", times_.size());
    write_atomic(dir_ + "/" + name, vtu_document(prop.particles(), prop.config().material, fragment_id));
    times_.push_back(prop.time());
    std::string pvd =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (std::size_t k = 0; k < times_.size(); ++k)
        pvd += fmt::format("    <DataSet timestep=\"{}\" part=\"0\" file=\"particles_{:04d}.vtu\"/>\n",
                           times_[k], k);
    pvd += "  </Collection>\n</VTKFile>\n";
    write_atomic(dir_ + "/particles.pvd", pvd);
}

}  // namespace fragsph
