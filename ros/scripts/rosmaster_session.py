#!/usr/bin/python3
"""Runs a command against a real ROS master of its own, and cleans up after it.

    rosmaster_session.py [--param NAME=JSON]... [--background 'CMD ARGS']... [--timeout S]
                         [--package-path DIR] [--keep-logs] -- CLIENT [ARGS...]

1. starts `rosmaster --core` on a free loopback port (ROS_MASTER_URI=http://127.0.0.1:PORT, ROS_IP
   127.0.0.1, ROS_HOME and ROS_LOG_DIR in a fresh temporary folder), and waits until it answers;
2. sets each --param on it (the value is JSON: 0.5, "object", [0, -1, 0]; anything that is not
   JSON is taken as a string);
3. starts each --background command (the node, a nodelet, ...) in a process group of its own,
   its output into the temporary folder;
4. runs CLIENT in the same environment, at most --timeout seconds (default 300);
5. stops everything it started (SIGINT to each process group, SIGKILL after 10 s), and removes
   the folder unless --keep-logs or a failure (then it prints where the logs are and their tails).

Exit status: the client's; 1 as well if a background process died before the client finished
(a node that crashed on a bad message is a failure even if the client did not notice); 2 for a
usage error; 124 when the client timed out. Nothing here sleeps to assert timing: every wait is for
a condition, with a deadline. Used by the ROS tests (test/ros/CMakeLists.txt) and the latency
benchmark (docs/ros.md).
"""

import argparse
import json
import os
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

MASTER_START_SECONDS = 30.0
STOP_SECONDS = 10.0
PR_SET_PDEATHSIG = 1


def new_process_group_dying_with_us():
    """In the child before exec: its own process group (stopped as a whole), and SIGKILL when
    this script dies, however it dies (ctest's timeout kills it with SIGKILL, no finally runs)."""
    os.setsid()
    try:
        import ctypes
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        pass


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def master_answers(uri):
    try:
        code, _, _ = xmlrpc.client.ServerProxy(uri).getPid("/rosmaster_session")
        return code == 1
    except (OSError, xmlrpc.client.Error):
        return False


class Session:
    def __init__(self, folder, keep_logs):
        self.folder = folder
        self.keep_logs = keep_logs
        self.processes = []  # (name, Popen, log path)
        self.env = dict(os.environ)

    def start(self, name, argv):
        log_path = os.path.join(self.folder, f"{len(self.processes):02d}_{name}.log")
        log = open(log_path, "wb")
        process = subprocess.Popen(argv, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL,
                                   preexec_fn=new_process_group_dying_with_us)
        log.close()
        self.processes.append((name, process, log_path))
        return process

    def start_master(self, rosmaster):
        for _ in range(5):
            port = free_port()
            uri = f"http://127.0.0.1:{port}"
            self.env.update({
                "ROS_MASTER_URI": uri,
                "ROS_IP": "127.0.0.1",
                "ROS_HOME": os.path.join(self.folder, "ros_home"),
                "ROS_LOG_DIR": os.path.join(self.folder, "ros_log"),
            })
            self.env.pop("ROS_HOSTNAME", None)
            master = self.start("rosmaster", [rosmaster, "--core", "-p", str(port), "-w", "4"])
            deadline = time.monotonic() + MASTER_START_SECONDS
            while time.monotonic() < deadline and master.poll() is None:
                if master_answers(uri):
                    return uri
                time.sleep(0.05)
            # The port was taken between free_port() and the master's bind, or it did not start.
            self.stop_one(master)
        raise RuntimeError("rosmaster did not start (see the logs)")

    def set_param(self, name, value):
        code, message, _ = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]).setParam(
            "/rosmaster_session", name, value)
        if code != 1:
            raise RuntimeError(f"setParam {name}: {message}")

    def stop_one(self, process):
        if process.poll() is not None:
            return
        try:
            os.killpg(process.pid, signal.SIGINT)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=STOP_SECONDS)
        except subprocess.TimeoutExpired:
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait()

    def stop_all(self):
        # Clients of the master first, the master last.
        for _, process, _ in reversed(self.processes):
            self.stop_one(process)

    def print_logs(self):
        for name, _, log_path in self.processes:
            if log_path == os.devnull:
                continue
            with open(log_path, "rb") as f:
                tail = f.read()[-6000:].decode("utf-8", "replace")
            print(f"--- {name} ({log_path}), last lines:\n{tail}", file=sys.stderr)


def parse_value(text):
    try:
        return json.loads(text)
    except ValueError:
        return text


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rosmaster", default=shutil.which("rosmaster") or "/usr/bin/rosmaster")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=JSON")
    parser.add_argument("--background", action="append", default=[], metavar="'CMD ARGS'")
    parser.add_argument("--package-path", action="append", default=[], metavar="DIR",
                        help="prepended to ROS_PACKAGE_PATH")
    parser.add_argument("--timeout", type=float, default=300.0)
    parser.add_argument("--keep-logs", action="store_true")
    parser.add_argument("--expect-status", type=int, default=None,
                        help="the client must exit with this status (then the session exits 0)")
    parser.add_argument("--expect-output", default=None, metavar="TEXT",
                        help="the client's output must contain TEXT")
    parser.add_argument("client", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    client = args.client[1:] if args.client[:1] == ["--"] else args.client
    if not client:
        parser.error("no client command after --")

    # SIGTERM or SIGHUP (a terminal closed, a CI runner stopping) cleans up as an error does.
    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, lambda n, _: sys.exit(128 + n))
    folder = tempfile.mkdtemp(prefix="pcl_grasp_ros_")
    session = Session(folder, args.keep_logs)
    if args.package_path:
        paths = args.package_path + [p for p in os.environ.get("ROS_PACKAGE_PATH", "").split(":") if p]
        session.env["ROS_PACKAGE_PATH"] = ":".join(paths)
    status = 1
    try:
        uri = session.start_master(args.rosmaster)
        for item in args.param:
            name, sep, value = item.partition("=")
            if not sep:
                parser.error(f"--param {item}: expected NAME=VALUE")
            session.set_param(name, parse_value(value))
        background = [session.start(os.path.basename(shlex.split(c)[0]), shlex.split(c))
                      for c in args.background]
        print(f"rosmaster_session: master {uri}, logs in {folder}", flush=True)
        capture = args.expect_output is not None
        client_log = os.path.join(folder, "client.log") if capture else os.devnull
        client_out = open(client_log, "wb") if capture else None
        client_process = subprocess.Popen(client, env=session.env,
                                          stdout=client_out, stderr=subprocess.STDOUT if capture else None,
                                          preexec_fn=new_process_group_dying_with_us)
        if client_out:
            client_out.close()
        session.processes.append((os.path.basename(client[0]), client_process, client_log))
        try:
            status = client_process.wait(timeout=args.timeout)
        except subprocess.TimeoutExpired:
            print(f"rosmaster_session: {client[0]} timed out after {args.timeout:.0f} s",
                  file=sys.stderr)
            session.stop_one(client_process)
            status = 124
        if args.expect_status is not None and status != 124:
            if status == args.expect_status:
                status = 0
            else:
                print(f"rosmaster_session: the client exited with {status}, expected "
                      f"{args.expect_status}", file=sys.stderr)
                status = 1
        if capture:
            with open(client_log, "rb") as f:
                output = f.read().decode("utf-8", "replace")
            sys.stdout.write(output)
            if args.expect_output not in output:
                print(f"rosmaster_session: the client's output lacks '{args.expect_output}'",
                      file=sys.stderr)
                status = status or 1
        for process, command in zip(background, args.background):
            if process.poll() is not None:
                print(f"rosmaster_session: '{command}' exited with {process.returncode} while "
                      f"the client ran", file=sys.stderr)
                status = status or 1
    except (RuntimeError, OSError) as e:
        print(f"rosmaster_session: error: {e}", file=sys.stderr)
        status = 1
    finally:
        session.stop_all()
        if status != 0:
            session.print_logs()
            print(f"rosmaster_session: logs kept in {folder}", file=sys.stderr)
        elif args.keep_logs:
            print(f"rosmaster_session: logs kept in {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
