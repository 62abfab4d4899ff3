# The Kubernetes manifests against the Kubernetes API's JSON schemas (kubernetes-models on
# Node.js, installed once into the cache outside the clone), and the broken copies that must be
# rejected. Skipped, with a line saying why, where node, npm or the npm packages are missing.
add_test(NAME kubernetes_manifests
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes/validate/run.sh)
# The first run installs the npm packages (about 30 s); later runs take seconds.
set_tests_properties(kubernetes_manifests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
