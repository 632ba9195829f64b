# nothing but comments

   # and blanks
	
