# biyon's own tests on every push: the README's test command, then media/ as an artifact.
name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      # Ubuntu 24.04 keeps unprivileged user namespaces from bubblewrap (AppArmor); the checker's sandbox needs them
      - name: Allow the checker's sandbox
        run: sudo sysctl -w kernel.apparmor_restrict_unprivileged_userns=0 || true
      - name: Tests
        run: bash scripts/test.sh
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: media
          path: media/
