# Sourced by sanitize.sh and fuzz.sh: every report is fatal, leaks are checked at exit,
# and only leaks inside ParaView/VTK's own libraries may be suppressed (sanitizers.supp).
# detect_stack_use_after_return is left off: its fake stacks slow the tests several times
# over, and the core keeps no pointers to locals beyond a call.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/scripts/checks/sanitizers.supp:print_suppressions=0
