"""The documentation agrees with the code and the committed measurements."""

import subprocess
import sys


def test_results_page_matches_the_committed_benchmark_outputs(source_dir):
    script = source_dir / "Testing" / "Benchmarks" / "update_results_page.py"
    result = subprocess.run([sys.executable, str(script), "--check"], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stderr


def test_documentation_links_resolve(source_dir):
    import re

    for page in [source_dir / "README.md", *sorted((source_dir / "Documentation").glob("*.md"))]:
        for target in re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", page.read_text()):
            assert (page.parent / target).exists(), f"{page.name}: broken link {target}"
