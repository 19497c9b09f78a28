# The documentation site: `mkdocs build --strict` (Debian mkdocs; .ci/run builds it) writes site/.
site_name: ehstune
site_description: Fuzzy-compensator tuning for electro-hydraulic servo controllers
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false
theme:
  name: mkdocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
nav:
  - Home: index.md
  - Install: install.md
  - Tutorial: tutorial.md
  - The model: MODEL.md
  - Configuration:
      - Guide: configuration.md
      - Reference (generated): reference/config.md
  - Command line:
      - Guide: cli.md
      - Reference (generated): reference/cli.md
  - Methods: methods.md
  - Results: results.md
  - Reports: reports.md
  - Exports: exports.md
  - Firmware: firmware.md
  - The library: library.md
  - Identification: identification.md
  - Robustness and sweeps: robustness.md
  - Scaling out:
      - Batch, shards, MPI, Dakota: scaling.md
      - MPI in detail: mpi.md
  - Performance: performance.md
  - Limits: limits.md
  - Security:
      - Overview: security.md
      - Escaping of input strings: security-escaping.md
  - Architecture: architecture.md
  - Testing and contributing: testing.md
