"""Checks a results.json of the Gradescope autograder (gradescope.cmake):
    check_gradescope_results.py results.json TASK
one test per check with name, score, max_score and output; the maxima add up to the sheet's
28 points, the scores to "score"; points are lost in TASK only, and each lost point says why."""
import json
import sys

results = json.load(open(sys.argv[1]))
task = sys.argv[2]
problems = []
tests = results.get("tests", [])
for test in tests:
    missing = [key for key in ("name", "score", "max_score", "output") if key not in test]
    if missing:
        problems.append(f"test {test.get('name', '?')} has no {', '.join(missing)}")
        continue
    if test["score"] != test["max_score"]:
        if not test["name"].startswith(task + " "):
            problems.append(f"'{test['name']}' lost points outside task {task}: {test['output']}")
        if not test["output"]:
            problems.append(f"'{test['name']}' lost points and says nothing about why")
# Points come in eighths: their float sums are exact.
if sum(test["max_score"] for test in tests) != 28:
    problems.append(f"the tests' max_score add up to {sum(t['max_score'] for t in tests)}, not the sheet's 28")
if sum(test["score"] for test in tests) != results.get("score"):
    problems.append(f"the tests' scores add up to {sum(t['score'] for t in tests)}, not the score {results.get('score')}")
if results.get("score", 28) >= 28:
    problems.append(f"the score is {results.get('score')}, but the submission loses points in {task}")
if problems:
    sys.exit("; ".join(problems))
print(f"results.json: {len(tests)} tests, score {results['score']}")
