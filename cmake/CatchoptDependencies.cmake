# Every dependency is a Debian 12 package (scripts/install_deps.sh installs
# them) and is found through its own CMake config or pkg-config module.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(SuiteSparse QUIET)        # used through Ceres (CHOLMOD)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of sweep cells
find_package(ZLIB REQUIRED)  # compressed profiles in sweep databases
find_package(Threads REQUIRED)

find_package(PkgConfig REQUIRED)
# Debian installs ipopt.pc under /usr/lib/pkgconfig.
set(ENV{PKG_CONFIG_PATH} "$ENV{PKG_CONFIG_PATH}:/usr/lib/pkgconfig")
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

if(CATCHOPT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CATCHOPT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
