# GitHub Classroom: grades a student's repository (made from the starter kit `grader release`
# writes, where this file is .github/workflows/classroom.yml) on every push, and reports the
# points to Classroom. The grader is the kit's own: public tests, the prebuilt references.
# The job's `run:` steps are run as written by the grader's tests (tests/release_test.cpp).
name: Autograding Tests
on: [push, workflow_dispatch, repository_dispatch]
permissions:
  checks: write
  actions: read
  contents: read
jobs:
  run-autograding-tests:
    runs-on: ubuntu-24.04
    if: github.actor != 'github-classroom[bot]'
    timeout-minutes: 30
    steps:
      - name: Checkout code
        uses: actions/checkout@v4
      - name: Build the grader
        run: ./setup.sh -DGRADER_BUILD_TESTS=OFF -DGRADER_BUILD_BENCHMARKS=OFF
      - name: Grade
        id: grader
        run: |
          build/grader grade --classroom classroom.json --color always || echo "the grader failed"
          if [ -s classroom.json ]; then
            echo "result=$(base64 -w0 classroom.json)" >> "$GITHUB_OUTPUT"
          else
            echo '{"version": 1, "status": "error", "max_score": 0, "tests": []}' > classroom.json
            echo "result=$(base64 -w0 classroom.json)" >> "$GITHUB_OUTPUT"
          fi
      - name: Keep the report and the images
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: grader-report
          path: grader-report/
      - name: Autograding Reporter
        uses: classroom-resources/autograding-grading-reporter@v1
        env:
          GRADER_RESULTS: "${{ steps.grader.outputs.result }}"
        with:
          runners: grader
