// `surge post vtk`: particle subsets and fields as .vtu/.pvd, bodies as .vtp (issue 6,
// acceptance 1 and 4), and the two computations behind it (vorticity, body pose).
#include "test_support.hpp"

#include "surge/post/body_surfaces.hpp"
#include "surge/post/parts.hpp"
#include "surge/post/vorticity.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

using namespace surge;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// (time, file) entries of a .pvd.
std::vector<std::pair<double, std::string>> read_pvd(const fs::path& p) {
    tinyxml2::XMLDocument doc;
    EXPECT_EQ(doc.LoadFile(p.string().c_str()), tinyxml2::XML_SUCCESS) << p;
    std::vector<std::pair<double, std::string>> out;
    const auto* coll = doc.FirstChildElement("VTKFile")->FirstChildElement("Collection");
    for (auto* e = coll->FirstChildElement("DataSet"); e; e = e->NextSiblingElement("DataSet"))
        out.emplace_back(e->DoubleAttribute("timestep"), e->Attribute("file"));
    return out;
}

// A 2-D lattice of fluid in rigid rotation v = Omega x r about the y axis.
post::Part rotating_lattice(double dp, double omega, std::vector<float>& mass) {
    post::Part p;
    p.dim = 2;
    for (int i = 0; i < 40; ++i)
        for (int k = 0; k < 40; ++k) {
            const double x = (i + 0.5) * dp - 0.2 * 40 * dp, z = (k + 0.5) * dp;
            p.id.push_back(std::uint32_t(p.id.size()));
            p.pos.insert(p.pos.end(), {x, 0.0, z});
            // Omega = (0, omega, 0): v = Omega x r = (omega z, 0, -omega x)
            p.vel.insert(p.vel.end(), {float(omega * z), 0.f, float(-omega * x)});
            p.rho.push_back(1000.f);
            p.press.push_back(0.f);
            p.type.push_back(ParticleType::Fluid);
            p.mk.push_back(1);
            mass.push_back(float(1000 * dp * dp));
        }
    return p;
}
}  // namespace

TEST(PostVtk, VorticityOfRigidRotationIsTwiceTheAngularVelocity) {
    // Interior particles (full kernel support): the difference-form curl of a linear field is
    // exact up to the lattice's kernel-gradient moment, sum V_b r_ab (x) grad W = -I within
    // ~1e-3 for Wendland at h/dp = 1.2 sqrt 2 (the same moment the solver's tests bound).
    const double dp = 0.01, omega = 1.5, h = 1.2 * std::sqrt(2.0) * dp;
    std::vector<float> mass;
    const post::Part p = rotating_lattice(dp, omega, mass);
    const auto w = post::vorticity(p, mass, h, 2);
    int interior = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.pos[3 * i], z = p.pos[3 * i + 2];
        if (std::fabs(x - (-0.2 * 40 * dp + 20 * dp)) > 15 * dp || std::fabs(z - 20 * dp) > 15 * dp) continue;
        ++interior;
        EXPECT_NEAR(w[3 * i + 1], 2 * omega, 0.01 * 2 * omega) << i;
        EXPECT_NEAR(w[3 * i], 0.0, 1e-6);
        EXPECT_NEAR(w[3 * i + 2], 0.0, 1e-6);
    }
    EXPECT_GT(interior, 500);
}

TEST(PostVtk, BodyPoseRecoversAKnownRigidMotion) {
    post::BodySurface b;
    b.mk = 31;
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k) {
            b.particle_ids.push_back(std::uint32_t(10 + 4 * i + k));
            b.particles0.emplace_back(1.0 + 0.0025 * i, 0.0, 0.04 + 0.0025 * k);
        }
    // 2-D: a turn of 30 degrees about y and a shift in x-z.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5235987755982988, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d t(0.3, 0.0, -0.01);
    post::Part part;
    std::map<std::uint32_t, std::size_t> index;
    for (std::size_t k = 0; k < b.particle_ids.size(); ++k) {
        const Eigen::Vector3d x = R * b.particles0[k] + t;
        index[b.particle_ids[k]] = k;
        part.pos.insert(part.pos.end(), {x.x(), x.y(), x.z()});
    }
    const Eigen::Isometry3d T = post::body_pose(b, part, index);
    EXPECT_LT((T.linear() - R).norm(), 1e-12);
    EXPECT_LT((T.translation() - t).norm(), 1e-12);
}

TEST(PostVtk, FlumeSubsetCountsFieldsTimesAndBodySurfaces) {
    test::TempDir d;
    const fs::path c = d / "flume";
    auto r = test::run_surge("gencase " + q(test::example("flume2d_coarse.xml")) + " " + q(c) + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = test::run_surge("run " + q(c) + " --tmax 0.02 --tout 0.01 --no-vtk --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(c / "out" / "parts.pvd"));

    // Acceptance 4: only fluid inside a box over the slope, with two fields.
    const double box[6] = {1.8, -1, 0.0, 2.2, 1, 0.06};
    r = test::run_surge("post vtk " + q(c) + " --only-type fluid --box 1.8,-1,0,2.2,1,0.06 --vars vel,press -o " +
                        q(d / "sub"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const post::RunFolder run(c);
    const auto entries = read_pvd(d / "sub" / "parts.pvd");
    ASSERT_EQ(entries.size(), run.part_files().size());
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const post::Part p = run.read(k);
        std::size_t expected = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            bool in = p.type[i] == ParticleType::Fluid;
            for (int a = 0; a < 3; ++a) in = in && p.pos[3 * i + a] >= box[a] && p.pos[3 * i + a] <= box[a + 3];
            expected += in;
        }
        EXPECT_GT(expected, 100u);
        EXPECT_NEAR(entries[k].first, p.time, 1e-8 * std::max(1.0, p.time));
        vtkNew<vtkXMLUnstructuredGridReader> rd;
        rd->SetFileName((d / "sub" / entries[k].second).string().c_str());
        rd->Update();
        vtkUnstructuredGrid* g = rd->GetOutput();
        EXPECT_EQ(std::size_t(g->GetNumberOfPoints()), expected) << entries[k].second;
        EXPECT_NE(g->GetPointData()->GetArray("Vel"), nullptr);
        EXPECT_NE(g->GetPointData()->GetArray("Press"), nullptr);
        EXPECT_EQ(g->GetPointData()->GetArray("Rhop"), nullptr) << "not asked for";
        for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
            double x[3];
            g->GetPoint(i, x);
            ASSERT_TRUE(x[0] >= box[0] && x[0] <= box[3] && x[2] >= box[2] && x[2] <= box[5]);
        }
    }

    // Acceptance 1: all particles with every field, vorticity included; the body as a solid.
    r = test::run_surge("post vtk " + q(c) + " --vars vel,press,rho,vorticity,type,mk,id");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path out = c / "post" / "vtk";
    const auto all = read_pvd(out / "parts.pvd");
    const auto bodies = read_pvd(out / "bodies.pvd");
    ASSERT_EQ(all.size(), 3u);
    ASSERT_EQ(bodies.size(), 3u);
    const post::Part last = run.read(2);
    vtkNew<vtkXMLUnstructuredGridReader> rd;
    rd->SetFileName((out / all[2].second).string().c_str());
    rd->Update();
    EXPECT_EQ(std::size_t(rd->GetOutput()->GetNumberOfPoints()), last.size());
    for (const char* f : {"Vel", "Press", "Rhop", "Vor", "Type", "Mk", "Idp"})
        EXPECT_NE(rd->GetOutput()->GetPointData()->GetArray(f), nullptr) << f;
    double surface0[3] = {0, 0, 0}, centroid0[3] = {0, 0, 0};
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(bodies[k].first, all[k].first, 1e-12);
        vtkNew<vtkXMLPolyDataReader> pr;
        pr->SetFileName((out / bodies[k].second).string().c_str());
        pr->Update();
        vtkPolyData* pd = pr->GetOutput();
        ASSERT_EQ(pd->GetNumberOfPolys(), 6) << "one box";
        ASSERT_NE(pd->GetCellData()->GetArray("Mk"), nullptr);
        EXPECT_EQ(pd->GetCellData()->GetArray("Mk")->GetTuple1(0), 31.0);
        // The surface is the drawn box (its centre is not the lattice particles' centroid on
        // a slope) moved as the particles move: at t = 0 it sits where it was drawn, later it
        // has moved with the particles' centroid (the rotation is tiny in 0.02 s: the offset
        // of 0.6 mm between the two centres turns by less than 1e-4 rad).
        double c3[3] = {0, 0, 0};
        for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
            double x[3];
            pd->GetPoint(i, x);
            for (int a = 0; a < 3; ++a) c3[a] += x[a] / 8;
        }
        const post::Part p = run.read(k);
        double cp[3] = {0, 0, 0};
        int n = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.type[i] == ParticleType::Floating) {
                for (int a = 0; a < 3; ++a) cp[a] += p.pos[3 * i + a] / 16;
                ++n;
            }
        ASSERT_EQ(n, 16);
        if (k == 0) {
            const Vec3 drawn = run.config().floatings.at(0).box_center;
            EXPECT_NEAR(c3[0], drawn.x(), 1e-12);
            EXPECT_NEAR(c3[2], drawn.z(), 1e-12);
            std::copy(c3, c3 + 3, surface0);
            std::copy(cp, cp + 3, centroid0);
        } else {
            EXPECT_NEAR(c3[0] - surface0[0], cp[0] - centroid0[0], 1e-7);
            EXPECT_NEAR(c3[2] - surface0[2], cp[2] - centroid0[2], 1e-7);
        }
        // Grown by dp/2 from the drawn 1 cm: the edge of the quad is 12.5 mm.
        double a0[3], a1[3];
        pd->GetPoint(0, a0);
        pd->GetPoint(4, a1);   // corner 0 and the corner across z
        EXPECT_NEAR(std::hypot(a1[0] - a0[0], a1[2] - a0[2]), 0.0125, 1e-9);
    }

    // Bad input names what was expected.
    r = test::run_surge("post vtk " + q(c) + " --vars vel,speed");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("speed"), std::string::npos) << r.output;
    r = test::run_surge("post vtk " + q(c) + " --box 1,2,3");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("expected 6 numbers"), std::string::npos) << r.output;
}
