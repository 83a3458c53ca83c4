"""The Linux system calls the sandbox's walls need, through ctypes on the C library.

Python 3.11 has no ``os.unshare`` and no binding for Landlock or seccomp, so these few calls are
made directly: :func:`prctl`, :func:`unshare`, :func:`drop_capabilities`, the Landlock ruleset
(:func:`landlock_abi`, :func:`landlock_confine`) and a seccomp BPF filter
(:func:`install_syscall_filter`). Each raises :class:`OSError` with the call's name and the
kernel's reason when it fails; none of them is tried on a machine other than Linux.
:mod:`tripsmt.planner.sandbox.walls` decides which are used, in what order, and says what stood.
"""

from __future__ import annotations

import ctypes
import errno
import os
import platform
import struct
import sys
from functools import cache

LINUX = sys.platform.startswith("linux")
MACHINE = platform.machine()

# prctl(2) options
PR_SET_PDEATHSIG, PR_GET_PDEATHSIG = 1, 2
PR_GET_SECCOMP, PR_SET_SECCOMP = 21, 22
PR_SET_NO_NEW_PRIVS, PR_GET_NO_NEW_PRIVS = 38, 39

# unshare(2) flags
CLONE_NEWNS, CLONE_NEWUSER, CLONE_NEWNET = 0x00020000, 0x10000000, 0x40000000


@cache
def _libc() -> ctypes.CDLL:
    libc = ctypes.CDLL(None, use_errno=True)
    libc.syscall.restype = ctypes.c_long
    libc.prctl.restype = ctypes.c_int
    return libc


def _fail(what: str) -> OSError:
    code = ctypes.get_errno()
    return OSError(code, f"{what}: {os.strerror(code)}")


def prctl(option: int, arg2: int = 0, arg3: int = 0, arg4: int = 0, arg5: int = 0) -> int:
    args = [ctypes.c_ulong(a) for a in (arg2, arg3, arg4, arg5)]
    result = _libc().prctl(ctypes.c_int(option), *args)
    if result == -1:
        raise _fail(f"prctl({option})")
    return result


def unshare(flags: int) -> None:
    if _libc().unshare(ctypes.c_int(flags)) == -1:
        raise _fail("unshare")


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32), ("inheritable", ctypes.c_uint32)]


def drop_capabilities() -> None:
    """Clear this thread's effective, permitted and inheritable capabilities (capset(2), version 3)."""
    header = _CapHeader(0x20080522, 0)
    data = (_CapData * 2)()
    if _libc().capset(ctypes.byref(header), data) == -1:
        raise _fail("capset")


def effective_capabilities() -> int:
    """The CapEff mask of /proc/self/status (0: none)."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("CapEff:"):
                return int(line.split()[1], 16)
    return 0


# --- Landlock ------------------------------------------------------------------------------
#: the generic system-call numbers (the same on every architecture listed)
LANDLOCK_MACHINES = ("x86_64", "aarch64", "arm64", "riscv64", "ppc64le", "s390x")
_CREATE_RULESET, _ADD_RULE, _RESTRICT_SELF = 444, 445, 446
_CREATE_RULESET_VERSION = 1
_RULE_PATH_BENEATH = 1

FS_EXECUTE = 1 << 0
#: ABI 1's file-system rights (execute, write, read, read a directory, remove and make things)
_FS_ABI1 = (1 << 13) - 1
_FS_REFER, _FS_TRUNCATE, _FS_IOCTL_DEV = 1 << 13, 1 << 14, 1 << 15
_NET_BIND_TCP, _NET_CONNECT_TCP = 1 << 0, 1 << 1
_SCOPE_ABSTRACT_UNIX_SOCKET, _SCOPE_SIGNAL = 1 << 0, 1 << 1


def _syscall(number: int, *args) -> int:
    result = _libc().syscall(ctypes.c_long(number), *args)
    if result == -1:
        raise _fail(f"syscall {number}")
    return result


def landlock_abi() -> int:
    """The kernel's Landlock ABI version (OSError: ENOSYS without Landlock, EOPNOTSUPP when off)."""
    if MACHINE not in LANDLOCK_MACHINES:
        raise OSError(errno.ENOSYS, f"Landlock's system-call numbers are not known for {MACHINE}")
    return _syscall(_CREATE_RULESET, None, ctypes.c_size_t(0), ctypes.c_uint32(_CREATE_RULESET_VERSION))


def landlock_confine(folder: int) -> list[str]:
    """Landlock this thread (and what it starts) so that it opens, makes, removes or runs no file
    outside the directory ``folder`` (a descriptor: where it may read and write, but run nothing);
    with ABI 4 it binds and connects no TCP socket, with ABI 6 it signals no process and reaches
    no abstract UNIX socket outside its domain. Needs no_new_privs (or CAP_SYS_ADMIN). Returns
    what it refuses, in words."""
    abi = landlock_abi()
    fs = _FS_ABI1 | (_FS_REFER if abi >= 2 else 0) | (_FS_TRUNCATE if abi >= 3 else 0) \
        | (_FS_IOCTL_DEV if abi >= 5 else 0)
    net = _NET_BIND_TCP | _NET_CONNECT_TCP if abi >= 4 else 0
    scoped = _SCOPE_ABSTRACT_UNIX_SOCKET | _SCOPE_SIGNAL if abi >= 6 else 0
    attr = struct.pack("QQQ", fs, net, scoped)[: 8 if abi < 4 else 16 if abi < 6 else 24]
    buf = ctypes.create_string_buffer(attr, len(attr))
    ruleset = _syscall(_CREATE_RULESET, buf, ctypes.c_size_t(len(attr)), ctypes.c_uint32(0))
    try:
        rule = ctypes.create_string_buffer(struct.pack("=Qi", fs & ~FS_EXECUTE, folder), 12)
        _syscall(_ADD_RULE, ctypes.c_int(ruleset), ctypes.c_int(_RULE_PATH_BENEATH), rule, ctypes.c_uint32(0))
        _syscall(_RESTRICT_SELF, ctypes.c_int(ruleset), ctypes.c_uint32(0))
    finally:
        os.close(ruleset)
    refused = ["opening, making or removing any file outside the work folder", "running any program"]
    if net:
        refused.append("TCP bind and connect")
    if scoped:
        refused.append("signals and abstract UNIX sockets outside the sandbox")
    return [f"Landlock ABI {abi}"] + refused


# --- seccomp ------------------------------------------------------------------------------
#: x86_64 system calls the filter refuses with EPERM: sockets, tracing other processes, mounts and
#: namespaces, new processes and programs, kernel modules and keys, identity and ownership
#: changes, device nodes, and interfaces that bypass filters (io_uring, bpf, handles)
_X86_64_REFUSED: dict[str, int] = {
    "socket": 41, "connect": 42, "accept": 43, "bind": 49, "listen": 50, "socketpair": 53, "accept4": 288,
    "ptrace": 101, "process_vm_readv": 310, "process_vm_writev": 311, "kcmp": 312, "pidfd_getfd": 438,
    "mount": 165, "umount2": 166, "pivot_root": 155, "chroot": 161, "unshare": 272, "setns": 308,
    "fsopen": 430, "fsconfig": 431, "fsmount": 432, "fspick": 433, "move_mount": 429, "open_tree": 428,
    "mount_setattr": 442,
    "fork": 57, "vfork": 58, "execve": 59, "execveat": 322,
    "kexec_load": 246, "kexec_file_load": 320, "init_module": 175, "finit_module": 313, "delete_module": 176,
    "reboot": 169, "swapon": 167, "swapoff": 168, "acct": 163, "quotactl": 179,
    "keyctl": 250, "add_key": 248, "request_key": 249, "bpf": 321, "perf_event_open": 298, "userfaultfd": 323,
    "io_uring_setup": 425, "io_uring_enter": 426, "io_uring_register": 427,
    "open_by_handle_at": 304, "name_to_handle_at": 303,
    "setuid": 105, "setgid": 106, "setreuid": 113, "setregid": 114, "setresuid": 117, "setresgid": 119,
    "setgroups": 116, "setfsuid": 122, "setfsgid": 123, "capset": 126,
    "setsid": 112, "setpgid": 109,  # leaving the process group the parent kills
    "chown": 92, "fchown": 93, "lchown": 94, "fchownat": 260, "mknod": 133, "mknodat": 259,
    "settimeofday": 164, "clock_settime": 227, "adjtimex": 159, "sethostname": 170, "setdomainname": 171,
    "iopl": 172, "ioperm": 173, "syslog": 103, "vhangup": 153, "uselib": 134,
}
_X86_64_CLONE, _X86_64_CLONE3 = 56, 435
_AUDIT_ARCH_X86_64 = 0xC000003E
_X32_BIT = 0x40000000
_CLONE_THREAD = 0x00010000
#: namespace flags a thread-creating clone may not carry
_CLONE_NAMESPACES = 0x7E020080  # NEWNS | NEWCGROUP | NEWUTS | NEWIPC | NEWUSER | NEWPID | NEWNET | NEWTIME

# classic BPF
_LD_W_ABS, _JEQ_K, _JGE_K, _JSET_K, _RET_K = 0x20, 0x15, 0x35, 0x45, 0x06
_RET_KILL_PROCESS, _RET_ERRNO, _RET_ALLOW = 0x80000000, 0x00050000, 0x7FFF0000
_SECCOMP_MODE_FILTER = 2
# struct seccomp_data: int nr; __u32 arch; __u64 instruction_pointer; __u64 args[6]
_NR, _ARCH, _ARG0_LOW = 0, 4, 16


def syscall_filter_program() -> list[tuple[int, int, int, int]]:
    """The filter as (code, jt, jf, k) instructions: another architecture (or x32) is refused;
    the calls of :data:`_X86_64_REFUSED` fail with EPERM; ``clone`` only makes threads, without
    new namespaces (a new process fails with EPERM); ``clone3``, whose flags a filter cannot
    read, fails with ENOSYS so that the C library falls back to ``clone``."""
    if MACHINE != "x86_64":
        raise OSError(errno.ENOSYS, f"the system-call filter knows the system-call numbers of x86_64 only, "
                                    f"not of {MACHINE}")
    refused = sorted(set(_X86_64_REFUSED.values()))
    prog: list[tuple] = [
        (_LD_W_ABS, 0, 0, _ARCH),
        (_JEQ_K, 1, 0, _AUDIT_ARCH_X86_64),
        (_RET_K, 0, 0, _RET_KILL_PROCESS),
        (_LD_W_ABS, 0, 0, _NR),
        (_JGE_K, "deny", 0, _X32_BIT),
        *[(_JEQ_K, "deny", 0, nr) for nr in refused],
        (_JEQ_K, "enosys", 0, _X86_64_CLONE3),
        (_JEQ_K, 0, "allow", _X86_64_CLONE),
        (_LD_W_ABS, 0, 0, _ARG0_LOW),
        (_JSET_K, 0, "deny", _CLONE_THREAD),
        (_JSET_K, "deny", "allow", _CLONE_NAMESPACES),
    ]
    labels = {"allow": len(prog), "deny": len(prog) + 1, "enosys": len(prog) + 2}
    prog += [(_RET_K, 0, 0, _RET_ALLOW), (_RET_K, 0, 0, _RET_ERRNO | errno.EPERM),
             (_RET_K, 0, 0, _RET_ERRNO | errno.ENOSYS)]
    out = []
    for i, (code, jt, jf, k) in enumerate(prog):
        jt = labels[jt] - i - 1 if isinstance(jt, str) else jt
        jf = labels[jf] - i - 1 if isinstance(jf, str) else jf
        assert 0 <= jt < 256 and 0 <= jf < 256
        out.append((code, jt, jf, k))
    return out


class _SockFprog(ctypes.Structure):
    _fields_ = [("len", ctypes.c_ushort), ("filter", ctypes.c_void_p)]


def install_syscall_filter() -> list[str]:
    """Install :func:`syscall_filter_program` on this thread (inherited by what it starts; it can
    never be removed). Needs no_new_privs (or CAP_SYS_ADMIN). Returns what it refuses, in words."""
    prog = syscall_filter_program()
    raw = b"".join(struct.pack("HBBI", *ins) for ins in prog)
    buf = ctypes.create_string_buffer(raw, len(raw))
    fprog = _SockFprog(len(prog), ctypes.cast(buf, ctypes.c_void_p))
    prctl(PR_SET_SECCOMP, _SECCOMP_MODE_FILTER, ctypes.addressof(fprog))
    return [f"seccomp BPF, {len(_X86_64_REFUSED)} calls refused", "sockets", "new processes and programs",
            "ptrace", "mounts and namespaces", "identity and ownership changes", "kernel modules and keys"]
