# The server's four parts, each a target linking only the parts beneath it (docs/architecture.md
# draws the arrows; the layering test reads them from these link lines, as it does the renderer's):
#
#   pipeline  a request loaded and its scene resolved, thickness bakes and their stores, the
#             render of a scene and its views; what the command line, the service and the fit share
#   service   the HTTP service (httplib), on the pipeline
#   fit       the translucency fit (NLopt), on the pipeline
#   cli       the commands (CLI11), the status line, the batch; the `lucent` executable
# Headers are included by part ("pipeline/...").
set(LUCENT_SERVER_PARTS pipeline service fit cli CACHE INTERNAL "the server's parts, lowest first")
foreach(part IN LISTS LUCENT_SERVER_PARTS)
  add_subdirectory(${part})
endforeach()
