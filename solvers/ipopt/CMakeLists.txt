# The Ipopt backend (interior point, exact sparse Hessian, MUMPS). Ipopt's
# headers are only included by the .cpp files.
catchopt_add_backend(ipopt REGISTER registerIpoptBackend
  SOURCES src/ipopt_solver.cpp src/ipopt_options.cpp src/ipopt_adapter.cpp
  LIBRARIES PkgConfig::IPOPT)
