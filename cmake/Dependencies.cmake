# Finds every dependency the standard Debian way (see shared/TOOLCHAIN.md).
# Order matters: Eigen and FCL before CGAL, because CGAL alters the module path.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
find_package(yaml-cpp REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML IOParallelXML ParallelMPI)
find_package(CGAL REQUIRED)
if(OVERSEA_TESTS)
  find_package(GTest REQUIRED)
endif()
# Post-processing runs on the Python that Debian's python3-matplotlib and
# python3-vtk9 install into (not whatever python3 comes first on PATH).
set(OVERSEA_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib and vtk for post/")
