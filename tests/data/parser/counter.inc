// Included in a loop by test_parser_hostile.cpp: counts how often it ran.
#declare Count = Count + 1;
