# pbe tests
