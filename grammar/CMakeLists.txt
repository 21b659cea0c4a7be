# grammar: PEGTL rules and the syntax tree. PEGTL is PRIVATE: it never leaks into a header.
