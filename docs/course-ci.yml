# A course repository's workflow (copy it to .github/workflows/ in the course's repository): render every task
# as GIF and MP4 for the slides and as an interactive replay page for the students, check the submissions in
# submissions/task6/, keep both as artifacts, and publish the replay pages (index.html links every task's) on the
# repository's GitHub Pages (Settings > Pages > Source: GitHub Actions).
# It checks out biyon beside the course; set BIYON_REPO to where your copy of biyon lives.
name: course
on: [push, workflow_dispatch]
env:
  BIYON_REPO: your-org/biyon
jobs:
  render-and-check:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - uses: actions/checkout@v4
        with:
          repository: ${{ env.BIYON_REPO }}
          path: biyon
      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"
      - name: Allow the checker's sandbox (Ubuntu 24.04 keeps user namespaces from bubblewrap)
        run: sudo sysctl -w kernel.apparmor_restrict_unprivileged_userns=0 || true
      - name: Set up biyon (system packages and biyon/.venv)
        run: bash biyon/scripts/setup.sh
      - name: Render every task (out/media/taskN.html and index.html are the replay pages)
        run: |
          source biyon/.venv/bin/activate
          biyon render --all --format gif,mp4,html --out out/media
          mkdir -p out/site && cp out/media/*.html out/site/
      - name: Check the class
        # exit 1 when a submission fails and 4 when one could not be run: the results say which, and they are
        # the point; exit 2 (a mistyped folder, a bad flag) fails the job
        run: |
          source biyon/.venv/bin/activate
          set +e
          biyon check 6 submissions/task6
          code=$?
          set -e
          [ "$code" -ne 2 ]
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: course
          path: |
            out/media/
            submissions/task6/results/
      - uses: actions/upload-pages-artifact@v3
        with:
          path: out/site/
  publish-pages:
    needs: render-and-check
    runs-on: ubuntu-latest
    permissions:
      pages: write
      id-token: write
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
