#!/usr/bin/python3
"""Lints the OpenAPI document a real `snowdem serve` answers with Spectral's
spectral:oas ruleset (which also validates it against the OpenAPI 3.1 schema),
with and without a token file; any error, warning, info or hint fails."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.request


def served_document(snowdem, tmp, token_file):
    log_path = os.path.join(tmp, "serve.log")
    cmd = [snowdem, "serve", "--listen", "127.0.0.1:0", "--db", os.path.join(tmp, "openapi.db"), "--workers", "0",
           "--bed-cache", os.path.join(tmp, "bed-cache")]
    if token_file:
        cmd += ["--token-file", token_file]
    with open(log_path, "w+") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            deadline = time.time() + 20
            while time.time() < deadline:
                log.seek(0)
                m = re.search(r"listening on (http://127\.0\.0\.1:\d+)", log.read())
                if m:
                    with urllib.request.urlopen(m.group(1) + "/openapi.json") as r:
                        return json.load(r)
                if proc.poll() is not None:
                    break
                time.sleep(0.1)
            log.seek(0)
            raise RuntimeError("snowdem serve did not start:\n" + log.read())
        finally:
            proc.terminate()
            proc.wait(timeout=30)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--snowdem", required=True)
    ap.add_argument("--spectral", required=True)
    ap.add_argument("--ruleset", required=True)
    ap.add_argument("--out", required=True, help="folder for the documents linted")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    failed = False
    with tempfile.TemporaryDirectory(prefix="snowdem-openapi-") as tmp:
        token = os.path.join(tmp, "token")
        with open(token, "w") as f:
            f.write("a-test-token-of-enough-length-0123456789\n")
        os.chmod(token, 0o600)
        for name, token_file in (("openapi.json", None), ("openapi-auth.json", token)):
            doc = served_document(args.snowdem, tmp, token_file)
            path = os.path.join(args.out, name)
            with open(path, "w") as f:
                json.dump(doc, f, indent=1)
            res = subprocess.run([args.spectral, "lint", "-r", args.ruleset, "-f", "json", "-F", "hint", "-q", path],
                                 capture_output=True, text=True)
            start = res.stdout.find("[")
            results = json.loads(res.stdout[start:res.stdout.rfind("]") + 1]) if start >= 0 else None
            if results is None:
                print(f"{name}: spectral gave no results (exit {res.returncode}):\n{res.stdout}{res.stderr}")
                failed = True
                continue
            for r in results:
                print(f"{name}: {r['code']} at {'.'.join(map(str, r['path']))}: {r['message']}")
            print(f"{name}: {len(results)} finding(s)")
            failed = failed or bool(results)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
