top: {brightness: 55.5, auto_exposure: yes}
