// A program of nothing but the library, linked whole (see CMakeLists.txt): it links only if
// the library calls no function of the exercise file; of its core layer alone, only if core
// calls nothing of rt.
int main()
{
    return 0;
}
