# lit configuration for the transcript tests: each .els script carries its
# RUN lines and its expected output (FileCheck lines) as comments.
import os

import lit.formats

config.name = "els-transcripts"
config.test_format = lit.formats.ShTest(execute_external=True)
config.suffixes = [".els"]
config.excludes = ["Inputs"]
config.test_source_root = os.path.dirname(__file__)
config.test_exec_root = os.path.join(lit_config.params.get("build", "/tmp"), "transcripts")

els = lit_config.params["els"]
filecheck = lit_config.params["filecheck"]
# Whole lines, exact spacing: extra or reordered output fails.
config.substitutions.append(("%check", filecheck + " --match-full-lines --strict-whitespace"))
config.substitutions.append(("%els", els))
config.environment["HOME"] = "/nonexistent"
config.environment["LC_ALL"] = "C"
for var in ("ASAN_OPTIONS", "LSAN_OPTIONS", "UBSAN_OPTIONS", "TMPDIR"):
    if var in os.environ:
        config.environment[var] = os.environ[var]
