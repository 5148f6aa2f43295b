/* LD_PRELOAD shim for CommitInterruptCase.sh: numbers every call quadsmooth makes to link,
 * rename, unlink and fsync (the calls that put its files in place), logs each with its
 * arguments (fsync's as the path of its file descriptor) to the file INTERRUPT_LOG, and raises
 * SIGINT just before call number INTERRUPT_AT_CALL=N, or just after it with N+ - as if Ctrl-C
 * came between two of the tool's system calls. Calls made by the signal handler itself are
 * logged too, marked "in handler". */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static long calls;
static long target = -1;
static int after;
static int logFd = -1;
static volatile sig_atomic_t interrupted;

static void Setup(void)
{
  static int done;
  if (done)
  {
    return;
  }
  done = 1;
  const char* at = getenv("INTERRUPT_AT_CALL");
  if (at && *at)
  {
    target = strtol(at, NULL, 10);
    after = strchr(at, '+') != NULL;
  }
  const char* log = getenv("INTERRUPT_LOG");
  if (log && *log)
  {
    logFd = open(log, O_WRONLY | O_CREAT | O_APPEND, 0644);
  }
}

/* Appends `text` to line (async-signal-safe: no stdio). */
static void Append(char* line, size_t room, const char* text)
{
  const size_t used = strlen(line);
  size_t n = strlen(text);
  if (used + n + 1 > room)
  {
    n = room - used - 1;
  }
  memcpy(line + used, text, n);
  line[used + n] = '\0';
}

static void Number(char* out, long value)
{
  char digits[24];
  int n = 0;
  do
  {
    digits[n++] = (char)('0' + value % 10);
    value /= 10;
  } while (value > 0);
  for (int i = 0; i < n; ++i)
  {
    out[i] = digits[n - 1 - i];
  }
  out[n] = '\0';
}

/* Logs the call, raises SIGINT before it if it is the one; returns its number. */
static long Enter(const char* name, const char* a, const char* b)
{
  Setup();
  const long number = ++calls;
  if (logFd >= 0)
  {
    char line[3 * 4096 + 64] = "";
    char digits[24];
    Number(digits, number);
    Append(line, sizeof line, digits);
    Append(line, sizeof line, " ");
    Append(line, sizeof line, name);
    Append(line, sizeof line, " ");
    Append(line, sizeof line, a ? a : "");
    if (b)
    {
      Append(line, sizeof line, " ");
      Append(line, sizeof line, b);
    }
    if (interrupted)
    {
      Append(line, sizeof line, " (in handler)");
    }
    Append(line, sizeof line, "\n");
    (void)!write(logFd, line, strlen(line));
  }
  if (number == target && !after)
  {
    interrupted = 1;
    raise(SIGINT);
  }
  return number;
}

static void Leave(long number)
{
  if (number == target && after)
  {
    const int saved = errno;
    interrupted = 1;
    raise(SIGINT);
    errno = saved;
  }
}

int rename(const char* from, const char* to)
{
  static int (*real)(const char*, const char*);
  if (!real)
  {
    real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  }
  const long number = Enter("rename", from, to);
  const int result = real(from, to);
  Leave(number);
  return result;
}

int link(const char* from, const char* to)
{
  static int (*real)(const char*, const char*);
  if (!real)
  {
    real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "link");
  }
  const long number = Enter("link", from, to);
  const int result = real(from, to);
  Leave(number);
  return result;
}

int unlink(const char* path)
{
  static int (*real)(const char*);
  if (!real)
  {
    real = (int (*)(const char*))dlsym(RTLD_NEXT, "unlink");
  }
  const long number = Enter("unlink", path, NULL);
  const int result = real(path);
  Leave(number);
  return result;
}

int fsync(int fd)
{
  static int (*real)(int);
  if (!real)
  {
    real = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
  }
  char self[64] = "/proc/self/fd/";
  char digits[24];
  Number(digits, fd);
  Append(self, sizeof self, digits);
  char path[4096];
  const ssize_t n = readlink(self, path, sizeof path - 1);
  path[n > 0 ? n : 0] = '\0';
  const long number = Enter("fsync", path, NULL);
  const int result = real(fd);
  Leave(number);
  return result;
}
