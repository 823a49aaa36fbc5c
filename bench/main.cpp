// PLACEHOLDER: the smoothbench CLI is being written this session.
int main() { return 1; }
