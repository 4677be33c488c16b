// cgal_doosabin — the reference for the subdivision benchmark, built by tests/bench/run.sh
// only when CGAL's headers are installed (libcgal-dev); nothing else needs it. Reads an OFF
// file into a Surface_mesh and prints the median milliseconds of three runs of CGAL's
// Doo-Sabin subdivision (LEVELS steps, each run on a fresh copy), then the face count.
// Usage: cgal_doosabin FILE.off LEVELS
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

typedef CGAL::Simple_cartesian<double> Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> SurfaceMesh;

int main(int argc, char **argv)
{
    if (argc != 3) { std::fprintf(stderr, "usage: cgal_doosabin FILE.off LEVELS\n"); return 2; }
    SurfaceMesh in;
    if (!CGAL::IO::read_OFF(argv[1], in)) { std::fprintf(stderr, "cannot read %s\n", argv[1]); return 1; }
    int levels = std::atoi(argv[2]);
    double t[3];
    std::size_t faces = 0;
    for (int r = 0; r < 3; r++) {
        SurfaceMesh m = in;
        auto t0 = std::chrono::steady_clock::now();
        CGAL::Subdivision_method_3::DooSabin_subdivision(m, CGAL::parameters::number_of_iterations(levels));
        auto t1 = std::chrono::steady_clock::now();
        t[r] = std::chrono::duration<double, std::milli>(t1 - t0).count();
        faces = m.number_of_faces();
    }
    std::sort(t, t + 3);
    std::printf("%.1f %zu\n", t[1], faces);
    return 0;
}
