# The malformed corpus: for each file, the diagnostic the loader must produce.
#   line:  1-based line of the problem (0: the whole file)
#   words: text the diagnostic must contain (all of them)
#   file:  the file the diagnostic names, when it is not the corpus file itself
#   allow_plugins: true when the case runs with consent to plugins (--allow-plugins)
# tests/loader/test_malformed_corpus.cpp checks each with the library and with the built
# `mindgraph validate` (exit code 2, the file and line on stderr, no crash).
syntax_unclosed_flow.yaml: {line: 3, words: [YAML syntax error]}
syntax_bad_indentation.yaml: {line: 4, words: [YAML syntax error]}
syntax_tab_indent.yaml: {line: 3, words: [YAML syntax error]}
empty.yaml: {line: 0, words: [empty]}
comments_only.yaml: {line: 0, words: [empty]}
not_a_mapping_list.yaml: {line: 1, words: [the document is a list, expected a mapping]}
not_a_mapping_scalar.yaml: {line: 1, words: [single value, expected a mapping]}
binary_nul.yaml: {line: 4, words: [NUL byte]}
binary_noise.yaml: {line: 1, words: [the document is]}
two_documents.yaml: {line: 3, words: [2 YAML documents]}
unknown_top_key.yaml: {line: 4, words: ["unknown key 'codelet'", "did you mean 'codelets'?"]}
unknown_memory_key.yaml: {line: 2, words: ["unknown key 'intial'", "did you mean 'initial'?"]}
unknown_codelet_key.yaml: {line: 6, words: ["unknown key 'inptus'", "did you mean 'inputs'?"]}
unknown_input_key.yaml: {line: 7, words: ["unknown key 'memroy'", "did you mean 'memory'?"]}
unknown_run_key.yaml: {line: 5, words: ["unknown key 'max_step'", "did you mean 'max_steps'?"]}
unknown_codelet_type.yaml: {line: 4, words: ["unknown codelet type 'test.sourse'", "did you mean 'test.source'?"]}
unknown_memory_type.yaml: {line: 3, words: ["unknown memory type 'doubel'", "did you mean 'double'?"]}
unknown_container_policy.yaml: {line: 2, words: ["unknown container policy 'random_flt'", "did you mean 'random_flat'?"]}
unknown_port.yaml: {line: 6, words: ["no output port 'outt'", "did you mean 'out'?"]}
missing_port.yaml: {line: 4, words: ["required input port 'b' is not connected"]}
port_type_mismatch.yaml: {line: 6, words: [has type double, "memory 'v' holds vector"]}
unknown_memory_reference.yaml: {line: 5, words: ["unknown memory 'rewrd'", "did you mean 'reward'?"]}
two_writers.yaml: {line: 4, words: ["already written by codelet 'first'"]}
unwritten_read.yaml: {line: 6, words: ["reads memory 'b'", nothing writes, external]}
dependency_cycle.yaml: {line: 4, words: [dependency cycle, "'first'", "'second'", previous]}
param_wrong_type.yaml: {line: 7, words: ["parameter 'alpha'", "found 'high'"]}
param_nan.yaml: {line: 6, words: ["parameter 'alpha'", finite, nan]}
param_inf.yaml: {line: 6, words: ["parameter 'value'", finite, inf]}
param_out_of_range.yaml: {line: 8, words: ["parameter 'alpha'", "[0, 1]", "found 1.5"]}
param_int_not_whole.yaml: {line: 6, words: ["parameter 'count'", "2.5"]}
param_unknown.yaml: {line: 7, words: ["no parameter 'alpa'", "did you mean 'alpha'?"]}
param_missing_required.yaml: {line: 3, words: ["required parameter 'rate' is missing"]}
param_bad_choice.yaml: {line: 6, words: ["parameter 'mode'", "signed|absolute", "signd"]}
param_list_item.yaml: {line: 9, words: ["parameter 'weights'", "item 1", "'two'"]}
param_list_expected.yaml: {line: 6, words: ["parameter 'names'", list of strings]}
threshold_out_of_range.yaml: {line: 6, words: [threshold, "[0, 1]"]}
run_mode_unknown.yaml: {line: 3, words: ["unknown run_mode 'onchange'", "did you mean 'on_change'?"]}
time_step_zero.yaml: {line: 3, words: [time_step_ms, "> 0"]}
enabled_not_bool.yaml: {line: 6, words: [enabled, true or false]}
extends_missing.yaml: {line: 2, words: [not found, "did you mean 'base.yaml'?"]}
extends_self.yaml: {line: 2, words: [extends cycle, extends_self.yaml -> extends_self.yaml]}
extends_cycle_a.yaml: {file: extends_cycle_b.yaml, line: 3, words: [extends cycle]}
extends_cycle_b.yaml: {file: extends_cycle_a.yaml, line: 2, words: [extends cycle]}
extends_not_a_path.yaml: {line: 1, words: [extends is a mapping]}
removes_unknown_codelet.yaml: {line: 3, words: ["removes codelet 'addr'", "did you mean 'adder'?"]}
unknown_plugin.yaml: {line: 3, allow_plugins: true, words: [plugin file, libno_such_plugin.so, not found]}
plugin_not_a_library.yaml: {line: 2, allow_plugins: true, words: [cannot load plugin, not_a_library.so]}
initial_bad_value.yaml: {line: 2, words: [initial value, not a vector]}
initial_on_container.yaml: {line: 5, words: [container, initial]}
duplicate_key.yaml: {line: 4, words: ["key 'src' appears twice", first at line 3]}
bad_memory_name.yaml: {line: 2, words: ["memory name 'my.memory'", not a plain name]}
codelet_not_a_mapping.yaml: {line: 3, words: ["declared as 'test.source'", "{type: test.source"]}
memories_not_a_mapping.yaml: {line: 1, words: [memories is a list, mapping]}
broadcast_not_a_list.yaml: {line: 3, words: ["broadcast is 'a'", list of memory names]}
world_unknown_type.yaml: {line: 2, words: ["unknown world type 'test_wrld'", "did you mean 'test_world'?"]}
world_bad_key.yaml: {line: 3, words: ["unknown key 'sise'", "did you mean 'size'?"]}
run_negative_episodes.yaml: {line: 2, words: [run.episodes, ">= 0"]}
run_binding_unknown_memory.yaml: {line: 5, words: ["unknown memory 'rewrd'", "did you mean 'reward'?"]}
recursive_alias.yaml: {line: 2, words: [nesting deeper]}
memory_no_type.yaml: {line: 2, words: ["memory 'a' has no type"]}
codelet_no_type.yaml: {line: 3, words: ["codelet 'src' has no type"]}
input_not_a_name.yaml: {line: 7, words: ["input 'in' is a list"]}
