# nothing here
# but comments
