control: 5
