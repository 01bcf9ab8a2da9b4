"""Child processes of Raystage's tests (plain Python, no ParaView, so that the GUI
runner can use it too): a free local port, the environment of a child mpiexec, a
pvserver under mpiexec that ends itself, waited for and always stopped."""
import os
import signal
import socket
import subprocess
import time


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def child_environment():
    """This process's environment without its MPI singleton's settings, which a child
    mpiexec must not inherit."""
    return {k: v for k, v in os.environ.items()
            if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PMI_"))}


def pvserver_command(mpiexec, pvserver, ranks, port, lifetime):
    """`mpiexec -np <ranks> pvserver` on `port`, ended by coreutils timeout after
    `lifetime` seconds even if the test that starts it is killed first."""
    return ["timeout", "--kill-after=10", str(lifetime), mpiexec, "--allow-run-as-root",
            "--oversubscribe", "-np", str(ranks), pvserver, "--force-offscreen-rendering",
            "--server-port=%d" % port]


def start_logged(command, log_path, env):
    """Starts `command` in a session of its own, its output into log_path; returns
    the process and the open log."""
    log = open(log_path, "w")
    print("starting: " + " ".join(command), flush=True)
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                               start_new_session=True)
    return process, log


def wait_until_listening(process, log_path, seconds):
    """Whether the server's log shows 'Accepting connection' within `seconds` (False
    as soon as the process has exited)."""
    deadline = time.time() + seconds
    while time.time() < deadline:
        with open(log_path) as log:
            if "Accepting connection" in log.read():
                return True
        if process.poll() is not None:
            return False
        time.sleep(0.25)
    return False


def stop_server(process, log):
    """Stops the server's process group: pvserver may outlive its client's session,
    so after a short wait it gets SIGTERM, then SIGKILL."""
    try:
        process.wait(timeout=5)
    except subprocess.TimeoutExpired:
        for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(process.pid, sig)
                process.wait(timeout=wait)
                break
            except (ProcessLookupError, subprocess.TimeoutExpired):
                pass
    log.close()
    print("server stopped (exit code %s)" % process.returncode, flush=True)
