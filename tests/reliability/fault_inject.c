/* fault_inject.c: an LD_PRELOAD library that makes system calls fail on command, so that the
 * real `tuft` program can be run into the failures a full or broken disk, a thread limit or
 * a memory limit give (docs/reliability.md, "Injected faults"). Nothing fails unless asked:
 *
 *   TUFT_FAULT_PATH=S          the file faults below apply only to files whose path contains S
 *                              (default: every regular file); the process's stdout and stderr
 *                              are never failed
 *   TUFT_FAULT_ERRNO=E         the error of a failed file call: ENOSPC (default), EIO, EDQUOT,
 *                              EFBIG or a number
 *   TUFT_FAULT_WRITE_AFTER=N   writes fail once N bytes in all were written to such files (a
 *                              write across the limit is cut short first, as on a full disk);
 *                              from then on, with ENOSPC or EDQUOT, statvfs reports no free
 *                              block, as a full file system does
 *   TUFT_FAULT_FSYNC=1         fsync and fdatasync of such files fail
 *   TUFT_FAULT_CLOSE=1         close of such files fails (the descriptor is closed, as Linux
 *                              does)
 *   TUFT_FAULT_RENAME=N        the N-th rename (1-based) whose source is such a file fails,
 *                              and every one after it
 *   TUFT_FAULT_THREADS=N       pthread_create fails with EAGAIN once N threads were created
 *   TUFT_FAULT_MALLOC_ABOVE=N  malloc, calloc, realloc and the aligned allocations of more than
 *                              N bytes return NULL (ENOMEM)
 *
 * Writes go through write, writev, pwrite and, for stdio streams (whose own writes glibc makes
 * internally, out of reach of LD_PRELOAD), fwrite, fputs and fputc.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

extern void* __libc_malloc(size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_realloc(void*, size_t);
extern void* __libc_memalign(size_t, size_t);

static long long setting(const char* name, long long fallback) {
  const char* text = getenv(name);
  if (!text || !*text) return fallback;
  return strtoll(text, NULL, 10);
}

static int faultErrno(void) {
  const char* text = getenv("TUFT_FAULT_ERRNO");
  if (!text || !*text || strcmp(text, "ENOSPC") == 0) return ENOSPC;
  if (strcmp(text, "EIO") == 0) return EIO;
  if (strcmp(text, "EDQUOT") == 0) return EDQUOT;
  if (strcmp(text, "EFBIG") == 0) return EFBIG;
  return (int)strtol(text, NULL, 10);
}

/* Whether `fd` is a regular file whose path contains TUFT_FAULT_PATH. */
static int targeted(int fd) {
  if (fd <= STDERR_FILENO) return 0;
  struct stat info;
  if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) return 0;
  const char* part = getenv("TUFT_FAULT_PATH");
  if (!part || !*part) return 1;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t length = readlink(link, path, sizeof path - 1);
  if (length < 0) return 0;
  path[length] = '\0';
  return strstr(path, part) != NULL;
}

static int targetedPath(const char* path) {
  const char* part = getenv("TUFT_FAULT_PATH");
  if (!part || !*part) return 1;
  return path && strstr(path, part) != NULL;
}

/* --- writes ---------------------------------------------------------------------------- */

static _Atomic long long written = 0;
static _Atomic int diskFull = 0;

/* How many of `count` bytes to `fd` may be written (0: fail with the fault's errno), or -1
 * when the write is not one to fault. */
static long long allowance(int fd, size_t count) {
  const long long limit = setting("TUFT_FAULT_WRITE_AFTER", -1);
  if (limit < 0 || !targeted(fd)) return -1;
  const long long before = atomic_fetch_add(&written, (long long)count);
  if (before + (long long)count <= limit) return -1;
  const int error = faultErrno();
  if (error == ENOSPC || error == EDQUOT) diskFull = 1;
  return before >= limit ? 0 : limit - before;
}

typedef ssize_t (*WriteFn)(int, const void*, size_t);
typedef ssize_t (*PwriteFn)(int, const void*, size_t, off_t);
typedef ssize_t (*WritevFn)(int, const struct iovec*, int);

ssize_t write(int fd, const void* data, size_t count) {
  static WriteFn real = NULL;
  if (!real) real = (WriteFn)dlsym(RTLD_NEXT, "write");
  const long long allowed = allowance(fd, count);
  if (allowed == 0) {
    errno = faultErrno();
    return -1;
  }
  if (allowed > 0) return real(fd, data, (size_t)allowed);
  return real(fd, data, count);
}

ssize_t pwrite(int fd, const void* data, size_t count, off_t offset) {
  static PwriteFn real = NULL;
  if (!real) real = (PwriteFn)dlsym(RTLD_NEXT, "pwrite");
  const long long allowed = allowance(fd, count);
  if (allowed == 0) {
    errno = faultErrno();
    return -1;
  }
  if (allowed > 0) return real(fd, data, (size_t)allowed, offset);
  return real(fd, data, count, offset);
}

ssize_t pwrite64(int fd, const void* data, size_t count, off_t offset) {
  return pwrite(fd, data, count, offset);
}

ssize_t writev(int fd, const struct iovec* parts, int n) {
  static WritevFn real = NULL;
  if (!real) real = (WritevFn)dlsym(RTLD_NEXT, "writev");
  size_t count = 0;
  for (int i = 0; i < n; ++i) count += parts[i].iov_len;
  const long long allowed = allowance(fd, count);
  if (allowed == 0) {
    errno = faultErrno();
    return -1;
  }
  if (allowed > 0) {
    /* Cut short: the first `allowed` bytes of the parts, as one write. */
    size_t left = (size_t)allowed;
    ssize_t done = 0;
    for (int i = 0; i < n && left > 0; ++i) {
      const size_t part = parts[i].iov_len < left ? parts[i].iov_len : left;
      static WriteFn plain = NULL;
      if (!plain) plain = (WriteFn)dlsym(RTLD_NEXT, "write");
      const ssize_t got = plain(fd, parts[i].iov_base, part);
      if (got < 0) return done > 0 ? done : got;
      done += got;
      left -= (size_t)got;
      if ((size_t)got < part) break;
    }
    return done;
  }
  return real(fd, parts, n);
}

typedef size_t (*FwriteFn)(const void*, size_t, size_t, FILE*);

/* A stdio stream that failed keeps its error flag, as glibc's own failed writes leave it. */
static void markError(FILE* stream) {
#ifdef _IO_ERR_SEEN
  stream->_flags |= _IO_ERR_SEEN;
#else
  (void)stream;
#endif
}

size_t fwrite(const void* data, size_t size, size_t n, FILE* stream) {
  static FwriteFn real = NULL;
  if (!real) real = (FwriteFn)dlsym(RTLD_NEXT, "fwrite");
  if (size == 0 || n == 0) return real(data, size, n, stream);
  const long long allowed = allowance(fileno(stream), size * n);
  if (allowed < 0) return real(data, size, n, stream);
  const size_t items = (size_t)allowed / size;
  const size_t done = items > 0 ? real(data, size, items, stream) : 0;
  errno = faultErrno();
  markError(stream);
  return done;
}

#undef fwrite_unlocked
size_t fwrite_unlocked(const void* data, size_t size, size_t n, FILE* stream) {
  return fwrite(data, size, n, stream);
}

int fputs(const char* text, FILE* stream) {
  const size_t length = strlen(text);
  return fwrite(text, 1, length, stream) == length ? 1 : EOF;
}

int fputc(int c, FILE* stream) {
  const unsigned char byte = (unsigned char)c;
  return fwrite(&byte, 1, 1, stream) == 1 ? byte : EOF;
}

#undef putc
int putc(int c, FILE* stream) {
  return fputc(c, stream);
}

typedef int (*StatvfsFn)(const char*, struct statvfs*);
typedef int (*FstatvfsFn)(int, struct statvfs*);

static void showFull(struct statvfs* info) {
  if (diskFull) info->f_bfree = info->f_bavail = 0;
}

int statvfs(const char* path, struct statvfs* info) {
  static StatvfsFn real = NULL;
  if (!real) real = (StatvfsFn)dlsym(RTLD_NEXT, "statvfs");
  const int result = real(path, info);
  if (result == 0) showFull(info);
  return result;
}

/* On 64-bit Linux struct statvfs64 is struct statvfs. */
int statvfs64(const char* path, struct statvfs64* info) {
  return statvfs(path, (struct statvfs*)info);
}

int fstatvfs(int fd, struct statvfs* info) {
  static FstatvfsFn real = NULL;
  if (!real) real = (FstatvfsFn)dlsym(RTLD_NEXT, "fstatvfs");
  const int result = real(fd, info);
  if (result == 0) showFull(info);
  return result;
}

/* --- fsync, close, rename -------------------------------------------------------------- */

typedef int (*FdFn)(int);

int fsync(int fd) {
  static FdFn real = NULL;
  if (!real) real = (FdFn)dlsym(RTLD_NEXT, "fsync");
  if (setting("TUFT_FAULT_FSYNC", 0) && targeted(fd)) {
    errno = faultErrno();
    return -1;
  }
  return real(fd);
}

int fdatasync(int fd) {
  static FdFn real = NULL;
  if (!real) real = (FdFn)dlsym(RTLD_NEXT, "fdatasync");
  if (setting("TUFT_FAULT_FSYNC", 0) && targeted(fd)) {
    errno = faultErrno();
    return -1;
  }
  return real(fd);
}

int close(int fd) {
  static FdFn real = NULL;
  if (!real) real = (FdFn)dlsym(RTLD_NEXT, "close");
  if (setting("TUFT_FAULT_CLOSE", 0) && targeted(fd)) {
    (void)real(fd);
    errno = faultErrno();
    return -1;
  }
  return real(fd);
}

static _Atomic long long renames = 0;

static int renameFails(const char* from) {
  const long long nth = setting("TUFT_FAULT_RENAME", 0);
  if (nth <= 0 || !targetedPath(from)) return 0;
  return atomic_fetch_add(&renames, 1) + 1 >= nth;
}

typedef int (*RenameFn)(const char*, const char*);
typedef int (*RenameatFn)(int, const char*, int, const char*);
typedef int (*Renameat2Fn)(int, const char*, int, const char*, unsigned);

int rename(const char* from, const char* to) {
  static RenameFn real = NULL;
  if (!real) real = (RenameFn)dlsym(RTLD_NEXT, "rename");
  if (renameFails(from)) {
    errno = faultErrno();
    return -1;
  }
  return real(from, to);
}

int renameat(int fromDir, const char* from, int toDir, const char* to) {
  static RenameatFn real = NULL;
  if (!real) real = (RenameatFn)dlsym(RTLD_NEXT, "renameat");
  if (renameFails(from)) {
    errno = faultErrno();
    return -1;
  }
  return real(fromDir, from, toDir, to);
}

int renameat2(int fromDir, const char* from, int toDir, const char* to, unsigned flags) {
  static Renameat2Fn real = NULL;
  if (!real) real = (Renameat2Fn)dlsym(RTLD_NEXT, "renameat2");
  if (renameFails(from)) {
    errno = faultErrno();
    return -1;
  }
  return real(fromDir, from, toDir, to, flags);
}

/* --- threads --------------------------------------------------------------------------- */

typedef int (*CreateFn)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
static _Atomic long long threads = 0;

int pthread_create(pthread_t* thread, const pthread_attr_t* attributes, void* (*run)(void*),
                   void* argument) {
  static CreateFn real = NULL;
  if (!real) real = (CreateFn)dlsym(RTLD_NEXT, "pthread_create");
  const long long most = setting("TUFT_FAULT_THREADS", -1);
  if (most >= 0 && atomic_fetch_add(&threads, 1) >= most) return EAGAIN;
  return real(thread, attributes, run, argument);
}

/* --- memory ---------------------------------------------------------------------------- */

static long long mallocLimit = -2; /* -2: not read yet, -1: no limit */

static int tooLarge(size_t size) {
  if (mallocLimit == -2) {
    /* getenv allocates nothing, so this is safe inside malloc. */
    mallocLimit = setting("TUFT_FAULT_MALLOC_ABOVE", -1);
  }
  if (mallocLimit < 0 || (long long)size <= mallocLimit) return 0;
  errno = ENOMEM;
  return 1;
}

void* malloc(size_t size) {
  return tooLarge(size) ? NULL : __libc_malloc(size);
}

void* calloc(size_t n, size_t size) {
  if (size != 0 && n > (size_t)-1 / size) {
    errno = ENOMEM;
    return NULL;
  }
  return tooLarge(n * size) ? NULL : __libc_calloc(n, size);
}

void* realloc(void* old, size_t size) {
  return tooLarge(size) ? NULL : __libc_realloc(old, size);
}

void* memalign(size_t alignment, size_t size) {
  return tooLarge(size) ? NULL : __libc_memalign(alignment, size);
}

void* aligned_alloc(size_t alignment, size_t size) {
  return memalign(alignment, size);
}

int posix_memalign(void** out, size_t alignment, size_t size) {
  if (tooLarge(size)) return ENOMEM;
  void* block = __libc_memalign(alignment, size);
  if (!block) return ENOMEM;
  *out = block;
  return 0;
}
