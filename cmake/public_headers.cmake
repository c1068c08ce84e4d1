# SPDX-License-Identifier: Apache-2.0
# The headers a library user includes, installed under include/biimaps/
# (so "compiler/plan.h" resolves with -I<prefix>/include/biimaps). Every
# header a public header includes is public too: the install test compiles
# each installed header on its own against the installed tree alone. The
# rest (scanners, bit streams, the linter's and renderer's internals, the
# simulator's controllers) stay private and may change without notice.
set(BIIMAPS_PUBLIC_HEADERS
  compiler/atomic_file.h
  compiler/binary_reader.h
  compiler/binary_writer.h
  compiler/byte_hash.h
  compiler/compact.h
  compiler/diagnostic.h
  compiler/diagnostics.def
  compiler/effective_priority.h
  compiler/file_io.h
  compiler/fingerprint.h
  compiler/frame_auth.h
  compiler/geodesy.h
  compiler/key_file.h
  compiler/operations.def
  compiler/plan.h
  compiler/plan_signature.h
  compiler/rule_help.def
  compiler/rule_help.h
  compiler/source_loc.h
  compiler/status.h
  compiler/status_frame.h
  compiler/stoplight_script_file.h
  compiler/xml_escape.h
  compiler/xml_frontend.h
  compiler/xml_writer.h
  schema/plan_schema.h
  lint/filter.h
  lint/linter.h
  render/dot_writer.h
  render/graphviz_renderer.h
  render/marks.h
  render/render_options.h
  executor/agent.h
  executor/blackboard.h
  executor/cost_model.h
  executor/explorer.h
  executor/goal_graph.h
  executor/goal_state.h
  executor/opt_selection.h
  executor/sim/acoustic_channel.h
  executor/sim/chart.h
  executor/sim/estimate.h
  executor/sim/invariants.h
  executor/sim/mcm_family.h
  executor/sim/random.h
  executor/sim/simulation.h
  executor/sim/stoplight_script.h
  executor/sim/study.h
  executor/sim/study_parts.h
  executor/sim/survey.h
  executor/sim/sweep.h
  executor/sim/sweep_parts.h
  executor/sim/timeline.h
  report/diagnostic_printer.h
  report/json_output.h
  report/lint_report.h
  report/rule_docs.h
  report/sarif_output.h
  report/source_cache.h
  report/terminal.h
)
