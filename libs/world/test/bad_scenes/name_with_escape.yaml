# expect-contains: key 'name': expected a string without control characters, got a string with character code 27
name: "x\e[31m"
