"""Run one command against a real two-node Ray cluster on this machine's loopback.

Usage: python ray_cluster_run.py TEMP_DIR PORT -- COMMAND...  (run it inside a private
network namespace, ``unshare --net``, so that Ray's nodes find no address but 127.0.0.1).

Starts a head node (``ray start --head --port PORT``) and a second node
(``ray start --address 127.0.0.1:PORT``), each with one CPU and a small object store,
waits until both are alive, runs COMMAND, and stops both nodes.  Each ``ray start`` runs
with ``--block`` and is stopped by terminating that process (which stops the node's own
processes): ``ray stop`` would stop every Ray process on the machine, other users' too.
Exits with COMMAND's exit code.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path


def ray_cli() -> str:
    exe = Path(sys.executable).with_name("ray")
    return str(exe) if exe.exists() else (shutil.which("ray") or "ray")


def start_node(args: list[str], log: Path) -> subprocess.Popen:
    common = ["--num-cpus", "1", "--object-store-memory", str(80 * 1024 * 1024),
              "--disable-usage-stats", "--block"]
    return subprocess.Popen([ray_cli(), "start", *args, *common], stdout=log.open("w"),
                            stderr=subprocess.STDOUT, start_new_session=True)


def alive_nodes(address: str) -> int:
    code = (f"import ray; ray.init(address={address!r}, log_to_driver=False); "
            "print(sum(n['Alive'] for n in ray.nodes()))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60)
    lines = out.stdout.strip().splitlines()
    return int(lines[-1]) if out.returncode == 0 and lines else 0


def stop(node: subprocess.Popen) -> None:
    if node.poll() is None:
        node.terminate()
        try:
            node.wait(timeout=30)
        except subprocess.TimeoutExpired:
            node.kill()
            node.wait()


def main(argv: list[str]) -> int:
    temp, port = argv[0], int(argv[1])
    command = argv[argv.index("--") + 1:]
    subprocess.run(["ip", "link", "set", "lo", "up"], check=True)
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    address = f"127.0.0.1:{port}"
    nodes = []
    try:
        nodes.append(start_node(["--head", "--port", str(port), "--node-ip-address",
                                 "127.0.0.1", "--include-dashboard", "false",
                                 "--temp-dir", temp], Path(temp) / "head.log"))
        time.sleep(3)
        nodes.append(start_node(["--address", address, "--node-ip-address", "127.0.0.1",
                                 "--node-manager-port", str(port + 1),
                                 "--object-manager-port", str(port + 2)],
                                Path(temp) / "node2.log"))
        deadline = time.monotonic() + 90
        while alive_nodes(address) < 2:
            if time.monotonic() > deadline or any(n.poll() is not None for n in nodes):
                print("the two-node cluster did not come up", file=sys.stderr)
                return 3
            time.sleep(2)
        return subprocess.run(command).returncode
    finally:
        for node in reversed(nodes):
            stop(node)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
