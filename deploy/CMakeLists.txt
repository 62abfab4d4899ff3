# The Kubernetes manifests against the Kubernetes API's JSON schemas (kubernetes-models on
# Node.js, installed once into the cache outside the clone), and the broken copies that must be
# rejected. Skipped, with a line saying why, where node, npm or the npm packages are missing.
add_test(NAME kubernetes_manifests
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes/validate/run.sh)
# The first run installs the npm packages (about 30 s); later runs take seconds.
set_tests_properties(kubernetes_manifests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The runtime stage of deploy/Dockerfile installs the package of every library the four
# programs link (the sanitizer builds link their runtimes too, which no image holds).
if(NOT ZERMELO_SANITIZE)
  add_test(NAME dockerfile_runtime_packages
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-runtime-packages.sh
      ${CMAKE_CURRENT_SOURCE_DIR}/Dockerfile
      $<TARGET_FILE:zermelo-server> $<TARGET_FILE:zermelo> $<TARGET_FILE:zermelo-plan>
      $<TARGET_FILE:zermelo-netcdf-probe>)
  # dpkg -S per library: 6 s of CPU, but 43 s of wall in a cold CI run and 132 s on a loaded
  # machine; the timeout only catches a hang.
  set_tests_properties(dockerfile_runtime_packages PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
