/* bcryptprimitives.dll for Wine 8, which lacks it: Rust's standard library
   on Windows imports ProcessPrng from it (Windows 10 and later have it).
   Forwards to RtlGenRandom. Built by tests/support/mod.rs with zig cc. */
#include <windows.h>
BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);
__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) { return SystemFunction036(data, (ULONG)length); }
